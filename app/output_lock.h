// An exclusive lock on an output folder for the whole run, so that two runs into one folder cannot
// mix their files: flock(2) on <folder>/.robosim.lock, which holds the holder's pid. The lock goes
// with the process (also when it is killed); the file stays. It is opened relative to the folder's
// descriptor and never through a symbolic link (one planted there is refused).
#pragma once

#include <string>

namespace robosim::app {

class OutputLock {
 public:
  // Takes the lock of the folder open as `dirfd` (named `folder` in messages); with wait = false
  // throws ParamError naming the holder (pid) if another run has it, with wait = true blocks until it
  // is free. Throws ParamError if the lock file cannot be made or is not a plain file.
  OutputLock(int dirfd, const std::string& folder, bool wait);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace robosim::app
