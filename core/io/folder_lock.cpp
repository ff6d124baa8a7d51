#include "core/io/folder_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip {
namespace {

// The PID in a lock file, or 0 when it holds none.
long lock_owner(const std::filesystem::path& path) {
  std::ifstream in(path);
  long pid = 0;
  in >> pid;
  return in ? pid : 0;
}

bool alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir) : path_(dir / ".lock") {
  acquire(fmt::format("output folder '{}'", dir.string()));
}

FolderLock::FolderLock(const std::filesystem::path& file, ForFile) : path_(file.string() + ".lock") {
  acquire(fmt::format("output file '{}'", file.string()));
}

void FolderLock::acquire(const std::string& what) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      const bool written = ::write(fd, pid.data(), pid.size()) == static_cast<ssize_t>(pid.size());
      ::close(fd);
      if (!written) throw IoError(path_.string(), "write", std::strerror(errno));
      return;
    }
    if (errno != EEXIST)
      throw InputError(fmt::format("lock file '{}' cannot be created ({}): expected a writable output folder",
                                   path_.string(), std::strerror(errno)));
    const long owner = lock_owner(path_);
    if (alive(owner) && owner != ::getpid())
      throw InputError(fmt::format("{} is in use by another run (pid {}, {}): expected one run per output", what, owner,
                                   path_.string()));
    std::filesystem::remove(path_);  // left by a killed run: take it over
  }
  throw InputError(fmt::format("lock file '{}' keeps reappearing: expected one run per output", path_.string()));
}

FolderLock::~FolderLock() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace whip
