// The one checked writer: every file the program writes goes through it. Each
// write, flush and close is checked, and a failure throws IoError naming the
// file and the operating system's message ("No space left on device").
//
//   - A result file (best.json, a CSV table, an MJCF export) is written to a
//     temporary name in the same folder and renamed into place by commit(),
//     so a reader never sees half a file; without commit() (an exception) the
//     temporary is removed and a file already at the final name is untouched.
//   - An append-only log (evaluations.csv, landscape rows, sweep records)
//     writes whole records and flushes each one, so a kill loses at most the
//     record being written.
//
// A file that cannot be created at all (a missing folder, a path under a
// regular file) is bad input: InputError, exit code 2.
#pragma once
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

namespace whip {

class OutputFile {
 public:
  enum class Mode { result, log, append_log };
  // result: see above. log: created or truncated; append_log: created or appended to.
  explicit OutputFile(std::filesystem::path path, Mode mode = Mode::result);
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&&) = delete;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();  // removes an uncommitted result's temporary; closes a log

  void write(std::string_view text);
  // A whole record (a line, the newline included by the caller): written and
  // flushed. When that fails, a log is cut back to its last whole record.
  void record(std::string_view text);
  void flush();
  // Result: flush, close and rename into place. Log: flush and close. Once only.
  void commit();

  OutputFile& operator<<(std::string_view text) {
    write(text);
    return *this;
  }
  OutputFile& operator<<(char c) {
    write(std::string_view(&c, 1));
    return *this;
  }
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, char> && !std::is_same_v<T, bool>, int> = 0>
  OutputFile& operator<<(T value) {
    return *this << std::string_view(std::to_string(value));
  }

  const std::filesystem::path& path() const { return path_; }  // the final name

 private:
  void fail(const char* operation, int error);
  void forget_temporary() noexcept;  // the temporary is gone or renamed: no longer removed on a signal
  std::filesystem::path path_, temporary_;
  std::FILE* file_ = nullptr;
  Mode mode_;
  std::unique_ptr<char[]> temporary_name_;  // a stable copy for remove_output_temporaries
  int slot_ = -1;                           // its place in the signal-time registry, -1: none
};

// Async-signal-safe: removes the temporary of every result file still being
// written. The program's signal handler calls it before it exits at once, so
// that SIGINT or SIGTERM leaves no NAME.part-PID behind.
void remove_output_temporaries() noexcept;

// Creates `dir` and its parents unless it is a folder already; a path under or
// at a regular file, or one that cannot be made, is bad input (InputError).
void create_output_folder(const std::filesystem::path& dir);

// A file's folder must exist (InputError naming both otherwise); an output folder
// (--out DIR) is created with its parents by create_output_folder instead.
void check_output_parent(const std::filesystem::path& file);

// A result file written at once (see OutputFile): `content` or nothing.
void write_file(const std::filesystem::path& path, std::string_view content);

}  // namespace whip
