// An exclusive advisory lock on a run directory, so that two processes (two
// sweeps, or a sweep and a hand-started `tarmac train`) cannot write the same
// run at once.
#ifndef TARMAC_UTIL_DIR_LOCK_H_
#define TARMAC_UTIL_DIR_LOCK_H_

#include <string>

namespace tarmac {

// Holds flock(LOCK_EX) on `dir`/.lock for its lifetime; the kernel releases it
// when the process ends, however it ends, so a crash leaves no stale lock.
class DirLock {
 public:
  // Creates `dir` if needed and takes the lock; throws InputError naming the
  // directory (and the pid written by the holder) if another process holds it.
  explicit DirLock(const std::string& dir);
  ~DirLock();

  // True if another process holds the lock of `dir` now (false when `dir` or
  // its lock file does not exist); creates nothing.
  static bool held_elsewhere(const std::string& dir);
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace tarmac

#endif  // TARMAC_UTIL_DIR_LOCK_H_
