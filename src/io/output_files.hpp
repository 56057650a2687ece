// Output files: checked before any work starts, written under a temporary name and renamed
// into place when complete.
//
// Contract for every command that writes a file (run -o / --csv, the analysis commands' --csv /
// -o, profile generate -o, sweep folders): all arguments and outputs are checked first
// (check_output_path), so a bad argument never creates, truncates or replaces a file; the file
// is then written as "<path>.part" and renamed over <path> only when complete
// (write_atomically), so an existing file is either kept as it was or replaced by a complete
// one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace vdsim {

enum class OutputKind { hdf5, csv, any };

// Throws InputError (file "command line", key `option`) when `path`:
// - is empty or a directory;
// - exists and !overwrite ("exists; pass --force");
// - names the wrong kind: an HDF5 output ending in .csv/.txt, a CSV ending in .h5/.hdf5;
// - lies in a directory that cannot be created or written (the OS reason, e.g. "Permission
//   denied"). A directory that does not exist yet is fine when its nearest existing ancestor is
//   writable (the commands create it when they write).
// Creates nothing (the write probe makes and removes a uniquely named file).
void check_output_path(const std::string& path, OutputKind kind, bool overwrite,
                       const std::string& option);

// Two outputs of one command must differ (e.g. --csv and -o); throws InputError otherwise.
void check_distinct_outputs(const std::string& a, const std::string& option_a, const std::string& b,
                            const std::string& option_b);

// Creates the directories above `path` (after check_output_path passed).
void make_parent_directories(const std::string& path);

// Calls write(part) with part = path + ".part", then renames part over path. When write
// throws (or the rename fails) the part file is removed and `path` is left as it was.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

// Free bytes for a new file at `path` (its nearest existing ancestor directory); -1 unknown.
std::int64_t free_bytes_for(const std::string& path);

// The OS reason for errno value `e` ("No such file or directory").
std::string os_error_text(int e);

}  // namespace vdsim
