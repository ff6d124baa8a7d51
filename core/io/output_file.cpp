#include "core/io/output_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "core/error.hpp"

namespace whip {

namespace {

const char* special_file_kind(const std::filesystem::file_status& status) {
  switch (status.type()) {
    case std::filesystem::file_type::character: return "a character device";
    case std::filesystem::file_type::block: return "a block device";
    case std::filesystem::file_type::fifo: return "a FIFO";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

std::string os_message(int error) { return std::generic_category().message(error); }

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  std::filesystem::path t = path;
  t += ".part-" + std::to_string(::getpid());
  return t;
}

// The temporaries being written, for remove_output_temporaries (a signal handler):
// lock-free slots of C strings that their OutputFile owns.
constexpr int kTemporarySlots = 64;
std::atomic<const char*> g_temporaries[kTemporarySlots];

int register_temporary(const char* name) noexcept {
  for (int i = 0; i < kTemporarySlots; ++i) {
    const char* expected = nullptr;
    if (g_temporaries[i].compare_exchange_strong(expected, name)) return i;
  }
  return -1;  // more than 64 at once: this one is only removed by its destructor
}

}  // namespace

void remove_output_temporaries() noexcept {
  for (auto& slot : g_temporaries) {
    const char* name = slot.load();
    if (name != nullptr) ::unlink(name);
  }
}

void OutputFile::forget_temporary() noexcept {
  if (slot_ >= 0) g_temporaries[slot_].store(nullptr);
  slot_ = -1;
}

OutputFile::OutputFile(std::filesystem::path path, Mode mode) : path_(std::move(path)), mode_(mode) {
  if (path_.empty()) throw InputError("output file name is empty: expected a path");
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path_, ec);
  if (std::filesystem::is_directory(status))
    throw InputError("output file '" + path_.string() + "' is a folder: expected a file path");
  check_output_parent(path_);
  // A device, a FIFO or a socket is never replaced by the rename, nor opened (a FIFO would block).
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw InputError("output file '" + path_.string() + "' is " + special_file_kind(status) +
                     ": expected a regular file or a new path");
  temporary_ = mode_ == Mode::result ? temporary_name(path_) : path_;
  if (mode_ == Mode::result) {
    const std::string& t = temporary_.native();
    temporary_name_ = std::make_unique<char[]>(t.size() + 1);
    std::memcpy(temporary_name_.get(), t.c_str(), t.size() + 1);
    slot_ = register_temporary(temporary_name_.get());
  }
  errno = 0;
  file_ = std::fopen(temporary_.c_str(), mode_ == Mode::append_log ? "ab" : "wb");
  if (file_ == nullptr) {
    const int error = errno;
    forget_temporary();
    throw InputError("output file '" + path_.string() + "' cannot be created (" + os_message(error) +
                     "): expected a writable path");
  }
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)),
      temporary_(std::move(other.temporary_)),
      file_(std::exchange(other.file_, nullptr)),
      mode_(other.mode_),
      temporary_name_(std::move(other.temporary_name_)),
      slot_(std::exchange(other.slot_, -1)) {}

OutputFile::~OutputFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    if (mode_ == Mode::result) {
      std::error_code ec;
      std::filesystem::remove(temporary_, ec);
    }
  }
  forget_temporary();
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
  forget_temporary();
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
    forget_temporary();
    throw IoError(path_.string(), "close", os_message(error));
  }
  if (mode_ != Mode::result) return;
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  forget_temporary();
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

void check_output_parent(const std::filesystem::path& file) {
  const std::filesystem::path parent = file.parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw InputError("output file '" + file.string() + "': its folder '" + parent.string() +
                     "' does not exist: expected an existing folder (files are not given new folders; output "
                     "folders are)");
}

}  // namespace whip
