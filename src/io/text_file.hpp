// Opening and reading the text files vdsim takes as input (configs, sweep files, profile CSVs,
// column files, contact tables), with the checks every such file needs before any work:
//
// - the file exists, is readable and is a regular file: a directory, a FIFO or a device is
//   refused at once (a FIFO would block forever), and a missing or unreadable file is reported
//   with the OS reason ("No such file or directory", "Permission denied");
// - it is text: a NUL byte or other binary control characters give "not a text file" once,
//   after at most one 64 KiB block has been read (not 20 errors echoing the garbage);
// - lines are read in a streaming way with a bound on their length, so a huge file without
//   newlines never sits in memory, and the interrupt flag (core/interrupt.hpp) is polled.
//
// Errors are vdsim::InputError naming the file (and line) with `what` ("config file",
// "profile file", ...).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace vdsim::io {

// Throws unless `path` is an existing, readable regular file (the OS reason when it is not).
void check_input_file(const std::string& path, const std::string& what);

// The whole file (configs): check_input_file, at most `max_bytes`, text only.
std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes = 16u << 20);

// Line by line, streaming. The '\n' (and a '\r' before it) is stripped.
class TextLineReader {
 public:
  static constexpr std::size_t max_line_bytes = 1u << 20;

  TextLineReader(std::string path, std::string what);  // check_input_file, then opens
  ~TextLineReader();
  TextLineReader(const TextLineReader&) = delete;
  TextLineReader& operator=(const TextLineReader&) = delete;

  // False at the end of the file. Throws InputError for binary data or an over-long line,
  // Interrupted when the user interrupted.
  bool next(std::string& line);
  int line_number() const { return line_; }  // of the line last returned (1-based)

 private:
  bool fill();
  std::string path_, what_;
  std::FILE* f_ = nullptr;
  std::string buf_;
  std::size_t pos_ = 0;
  bool eof_ = false;
  int line_ = 0;
  std::size_t offset_ = 0;  // file offset of buf_[0]
};

// True when `data` has bytes no text file holds (NUL, or control characters other than tab,
// newline, carriage return, form feed); `at` is set to the first one.
bool looks_binary(const char* data, std::size_t n, std::size_t* at = nullptr);

// `s` without leading and trailing blanks, tabs and carriage returns (CRLF files).
std::string trim_blanks(const std::string& s);

}  // namespace vdsim::io
