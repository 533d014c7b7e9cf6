#pragma once
// One writer per output folder: a run, a sweep or a merge holds an exclusive flock on
// DIR/.grader-sim.lock while it writes there. A second writer is refused at once (InputError,
// exit 2, naming the holder's pid) instead of interleaving its rows with the first's. The kernel
// drops the lock when the holder exits, even by kill -9, so a stale lock file blocks nothing.
#include <string>

namespace gs {

class DirLock {
 public:
  explicit DirLock(const std::string& dir);  // the directory exists; InputError when it is held
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  static const char* fileName() { return ".grader-sim.lock"; }

 private:
  int fd_ = -1;
};

}  // namespace gs
