#pragma once
// A live run's hold on its output folder: an exclusive flock(2) on DIR/.granhydro.lock, with the
// holder's pid in the file, held from before the folder is touched until the run ends. The kernel
// drops the lock when the process ends, however it ends (kill -9 included), so a dead run never
// blocks its folder. The file itself is never removed: a second process that recreated it could
// lock a new file while the first still holds the old one.
#include <string>

namespace granhydro {

class FolderLock {
 public:
  FolderLock() = default;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();  // releases it (a run called from a test ends; the next may take the folder)

  // Takes the lock of the folder `dir` (which must exist). Returns "" on success, else why not:
  // with the holder's pid when another run holds it.
  std::string take(const std::string& dir);

  // The lock file's name (not a file of the run's: --overwrite keeps it, and a folder holding only
  // it counts as empty).
  static const char* file_name() { return ".granhydro.lock"; }

 private:
  int fd_ = -1;
};

}  // namespace granhydro
