#include "core/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "core/error.hpp"

namespace whip {

namespace {

std::string os_message(int error) { return std::generic_category().message(error); }

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  std::filesystem::path t = path;
  t += ".part-" + std::to_string(::getpid());
  return t;
}

}  // namespace

OutputFile::OutputFile(std::filesystem::path path, Mode mode) : path_(std::move(path)), mode_(mode) {
  if (path_.empty()) throw InputError("output file name is empty: expected a path");
  std::error_code ec;
  if (std::filesystem::is_directory(path_, ec))
    throw InputError("output file '" + path_.string() + "' is a folder: expected a file path");
  temporary_ = mode_ == Mode::result ? temporary_name(path_) : path_;
  errno = 0;
  file_ = std::fopen(temporary_.c_str(), mode_ == Mode::append_log ? "ab" : "wb");
  if (file_ == nullptr)
    throw InputError("output file '" + path_.string() + "' cannot be created (" + os_message(errno) +
                     "): expected a writable path");
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)),
      temporary_(std::move(other.temporary_)),
      file_(std::exchange(other.file_, nullptr)),
      mode_(other.mode_) {}

OutputFile::~OutputFile() {
  if (file_ == nullptr) return;
  std::fclose(file_);
  if (mode_ == Mode::result) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void OutputFile::fail(const char* operation, int error) {
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  if (mode_ == Mode::result) {
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
  throw IoError(path_.string(), operation, os_message(error));
}

void OutputFile::write(std::string_view text) {
  if (file_ == nullptr) throw IoError(path_.string(), "write", "the file is already closed");
  if (text.empty()) return;
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write", errno ? errno : EIO);
}

void OutputFile::flush() {
  if (file_ == nullptr) return;
  errno = 0;
  if (std::fflush(file_) != 0) fail("write", errno ? errno : EIO);
}

void OutputFile::record(std::string_view text) {
  if (file_ == nullptr) throw IoError(path_.string(), "write", "the file is already closed");
  const long before = std::ftell(file_);  // records are flushed whole: the file ends here
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), file_) == text.size() && std::fflush(file_) == 0) return;
  const int error = errno ? errno : EIO;
  if (mode_ != Mode::result && before >= 0) {  // drop the torn record: the log ends with a whole one
    const int fd = ::dup(::fileno(file_));
    std::fclose(file_);  // may flush a part of the record once more; truncated away below
    file_ = nullptr;
    if (fd >= 0) {
      if (::ftruncate(fd, before) != 0) { /* the torn line stays; a resume redoes it */ }
      ::close(fd);
    }
  }
  fail("write", error);
}

void OutputFile::commit() {
  if (file_ == nullptr) throw IoError(path_.string(), "close", "the file is already closed");
  flush();
  std::FILE* f = std::exchange(file_, nullptr);
  errno = 0;
  if (std::fclose(f) != 0) {
    const int error = errno ? errno : EIO;
    file_ = nullptr;
    if (mode_ == Mode::result) {
      std::error_code ec;
      std::filesystem::remove(temporary_, ec);
    }
    throw IoError(path_.string(), "close", os_message(error));
  }
  if (mode_ != Mode::result) return;
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    throw IoError(path_.string(), "rename into place", ec.message());
  }
}

void create_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (dir.empty() || std::filesystem::is_directory(dir, ec)) return;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError("output folder '" + dir.string() + "' cannot be created (" +
                     (ec ? ec.message() : std::string("a file of that name exists")) + "): expected a writable folder");
}

void write_file(const std::filesystem::path& path, std::string_view content) {
  OutputFile f(path, OutputFile::Mode::result);
  f.write(content);
  f.commit();
}

}  // namespace whip
