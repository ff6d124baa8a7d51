// One run per output folder: DIR/.lock holds the running process's PID,
// created exclusively (O_EXCL); or one run per output file: FILE.lock. A second run into the folder is refused while
// that process lives; a lock left by a killed run (its PID gone) is taken over.
// The lock is removed when the FolderLock is destroyed.
#pragma once
#include <filesystem>

namespace whip {

class FolderLock {
 public:
  // Throws InputError naming the folder and the PID holding it.
  explicit FolderLock(const std::filesystem::path& dir);
  struct ForFile {};
  // The lock of one output file (a landscape CSV): FILE.lock beside it.
  FolderLock(const std::filesystem::path& file, ForFile);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  void acquire(const std::string& what);  // what: "output folder 'DIR'" or "output file 'FILE'"
  std::filesystem::path path_;
};

}  // namespace whip
