#pragma once
// One run per output folder: an exclusive flock(2) on DIR/.lock, held for as
// long as the run writes there. The kernel drops the lock with its holder, so a
// run killed by any signal leaves no lock behind: the file stays, unlocked.
// The holder writes its pid into the file, so that a refused run can name it.
#include <stdexcept>
#include <string>

namespace dsem {

struct FolderBusy : std::runtime_error {
  FolderBusy(const std::string& dir, long pid);
  std::string dir;
  long holderPid;  // 0 when the holder's pid could not be read
};

class FolderLock {
 public:
  // Creates DIR (and DIR/.lock) when missing and takes the lock. Throws
  // FolderBusy when another open lock holds it, std::runtime_error when the
  // folder or the lock file cannot be made (naming the reason).
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace dsem
