// One run per output folder: DIR/.lock holds the running process's PID,
// created exclusively (O_EXCL). A second run into the folder is refused while
// that process lives; a lock left by a killed run (its PID gone) is taken over.
// The lock is removed when the FolderLock is destroyed.
#pragma once
#include <filesystem>

namespace whip {

class FolderLock {
 public:
  // Throws InputError naming the folder and the PID holding it.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::filesystem::path path_;
};

}  // namespace whip
