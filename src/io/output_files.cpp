#include "io/output_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/errors.hpp"

namespace vdsim {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

[[noreturn]] void bad(const std::string& option, const std::string& msg) {
  throw InputError({{"command line", 0, 0, option, msg}});
}

// The nearest ancestor of `dir` that exists ("." for a relative name without one).
fs::path existing_ancestor(fs::path dir) {
  std::error_code ec;
  if (dir.empty()) dir = ".";
  while (!fs::exists(dir, ec)) {
    const fs::path up = dir.parent_path();
    if (up.empty() || up == dir) return ".";
    dir = up;
  }
  return dir;
}

}  // namespace

std::string os_error_text(int e) {
  return std::error_code(e, std::generic_category()).message();
}

void check_output_path(const std::string& path, OutputKind kind, bool overwrite,
                       const std::string& option) {
  if (path.empty()) bad(option, "the output file name is empty");
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec))
    bad(option, "output file '" + path + "' is a directory; give a file name");
  const std::string ext = lower_extension(p);
  if (kind == OutputKind::hdf5 && (ext == ".csv" || ext == ".txt" || ext == ".tsv"))
    bad(option, "output file '" + path + "' would be HDF5 under a " + ext +
                    " name; give a .h5 name here (a CSV is written by --csv)");
  if (kind == OutputKind::csv && (ext == ".h5" || ext == ".hdf5" || ext == ".he5"))
    bad(option, "output file '" + path + "' would be CSV text under an HDF5 (" + ext +
                    ") name; give a .csv name here (HDF5 is written by -o)");
  if (fs::exists(p, ec) && !overwrite)
    bad(option, "output file '" + path +
                    "' already exists; pass --force to overwrite it, or choose another name");
  const fs::path parent = p.parent_path();
  const fs::path dir = existing_ancestor(parent);
  if (!fs::is_directory(dir, ec))
    bad(option, "cannot write '" + path + "': '" + dir.string() + "' is not a directory");
  // A real probe, not access(2): it also sees read-only file systems, ACLs and root's limits.
  const std::string probe = (dir / (".vdsim-write-probe-" + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    const int e = errno;
    if (e != EEXIST)
      bad(option,
          "cannot write '" + path + "' in directory '" + dir.string() + "': " + os_error_text(e));
  } else {
    ::close(fd);
    ::unlink(probe.c_str());
  }
}

void check_distinct_outputs(const std::string& a, const std::string& option_a, const std::string& b,
                            const std::string& option_b) {
  if (a.empty() || b.empty()) return;
  std::error_code ec;
  const fs::path pa = fs::weakly_canonical(a, ec), pb = fs::weakly_canonical(b, ec);
  if (pa == pb)
    bad(option_b,
        option_a + " and " + option_b + " name the same file '" + b + "'; give each its own name");
}

void make_parent_directories(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create directory '" + dir.string() + "': " + ec.message());
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  const std::string part = path + ".part";
  std::error_code ec;
  try {
    make_parent_directories(path);
    write(part);
  } catch (...) {
    fs::remove(part, ec);
    throw;
  }
  fs::rename(part, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(part, ec);
    throw Error("cannot rename '" + part + "' to '" + path + "': " + why);
  }
}

std::int64_t free_bytes_for(const std::string& path) {
  std::error_code ec;
  const auto info = fs::space(existing_ancestor(fs::path(path).parent_path()), ec);
  if (ec) return -1;
  return static_cast<std::int64_t>(info.available);
}

}  // namespace vdsim
