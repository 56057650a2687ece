#include "io/text_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/errors.hpp"
#include "core/interrupt.hpp"

namespace vdsim::io {

namespace {

[[noreturn]] void bad(const std::string& path, int line, const std::string& msg) {
  throw InputError({{path, line, 0, "", msg}});
}

std::string os_text(int e) {
  return std::error_code(e, std::generic_category()).message();
}

constexpr std::size_t kBlock = 64u << 10;

std::string binary_message(const std::string& what, std::size_t offset) {
  return "not a text file (binary data at byte " + std::to_string(offset) + "); a " + what +
         " is text";
}

}  // namespace

bool looks_binary(const char* data, std::size_t n, std::size_t* at) {
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(data[i]);
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f') {
      if (at) *at = i;
      return true;
    }
  }
  return false;
}

void check_input_file(const std::string& path, const std::string& what) {
  if (path.empty()) bad(path, 0, "no " + what + " given (an empty file name)");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    bad(path, 0, "cannot open the " + what + ": " + os_text(errno));
  if (S_ISDIR(st.st_mode)) bad(path, 0, "is a directory, not a " + what);
  if (!S_ISREG(st.st_mode))
    bad(path, 0,
        std::string("is ") + (S_ISFIFO(st.st_mode) ? "a FIFO (named pipe)" : "not a regular file") +
            ", not a " + what + "; give a regular file (a pipe would be waited on forever)");
}

std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes) {
  check_input_file(path, what);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) bad(path, 0, "cannot open the " + what + ": " + os_text(errno));
  std::string text;
  char block[kBlock];
  for (;;) {
    const std::size_t n = std::fread(block, 1, sizeof block, f);
    std::size_t at = 0;
    if (looks_binary(block, n, &at)) {
      std::fclose(f);
      bad(path, 0, binary_message(what, text.size() + at));
    }
    if (text.size() + n > max_bytes) {
      std::fclose(f);
      bad(path, 0,
          "is larger than " + std::to_string(max_bytes >> 20) + " MiB; a " + what +
              " is a few kB (is this the right file?)");
    }
    text.append(block, n);
    if (n < sizeof block) break;
  }
  const bool failed = std::ferror(f) != 0;
  const int e = errno;
  std::fclose(f);
  if (failed) bad(path, 0, "error reading the " + what + ": " + os_text(e));
  return text;
}

TextLineReader::TextLineReader(std::string path, std::string what)
    : path_(std::move(path)), what_(std::move(what)) {
  check_input_file(path_, what_);
  f_ = std::fopen(path_.c_str(), "rb");
  if (!f_) bad(path_, 0, "cannot open the " + what_ + ": " + os_text(errno));
}

TextLineReader::~TextLineReader() {
  if (f_) std::fclose(f_);
}

bool TextLineReader::fill() {
  if (eof_) return false;
  // ~1 ms of parsing per block: the interrupt flag is seen well within 0.1 s.
  throw_if_interrupted("reading " + path_);
  offset_ += pos_;
  buf_.erase(0, pos_);
  pos_ = 0;
  const std::size_t old = buf_.size();
  buf_.resize(old + kBlock);
  const std::size_t n = std::fread(buf_.data() + old, 1, kBlock, f_);
  buf_.resize(old + n);
  if (n < kBlock) {
    if (std::ferror(f_))
      bad(path_, line_ + 1, "error reading the " + what_ + ": " + os_text(errno));
    eof_ = true;
  }
  std::size_t at = 0;
  if (looks_binary(buf_.data() + old, n, &at))
    bad(path_, 0, binary_message(what_, offset_ + old + at));
  return n > 0;
}

bool TextLineReader::next(std::string& line) {
  for (;;) {
    const std::size_t nl = buf_.find('\n', pos_);
    if (nl != std::string::npos) {
      line.assign(buf_, pos_, nl - pos_);
      pos_ = nl + 1;
      break;
    }
    if (buf_.size() - pos_ > max_line_bytes)
      bad(path_, line_ + 1,
          "a line longer than " + std::to_string(max_line_bytes >> 20) + " MiB; not a " + what_);
    if (!fill()) {
      if (pos_ >= buf_.size()) return false;
      line.assign(buf_, pos_, std::string::npos);
      pos_ = buf_.size();
      break;
    }
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  ++line_;
  return true;
}

std::string trim_blanks(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

}  // namespace vdsim::io
