#include "app/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "scenarios/params.h"

namespace robosim::app {

OutputLock::OutputLock(int dirfd, const std::string& folder, bool wait) {
  const std::string path = folder + "/.robosim.lock";
  fd_ = ::openat(dirfd, ".robosim.lock", O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
  if (fd_ < 0 && errno == ELOOP) {
    throw scenarios::ParamError("the lock file '" + path + "' is a symbolic link: robosim does not follow links in an " +
                                "output folder; remove it, or choose another --out");
  }
  if (fd_ < 0) throw scenarios::ParamError("cannot create the lock file '" + path + "': " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw scenarios::ParamError("the lock file '" + path + "' is not a plain file: remove it, or choose another --out");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) throw scenarios::ParamError("cannot lock '" + path + "': " + std::strerror(errno));
    if (!wait) {
      char buf[32] = {0};
      const ssize_t n = ::pread(fd_, buf, sizeof(buf) - 1, 0);
      const std::string holder = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string("unknown");
      ::close(fd_);
      fd_ = -1;
      throw scenarios::ParamError("output folder '" + folder + "' is in use by another run (pid " + holder +
                                  "): wait for it, choose another --out, or pass --wait");
    }
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) throw scenarios::ParamError("cannot lock '" + path + "': " + std::strerror(errno));
    }
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds without the pid; a waiting run would name the holder "unknown".
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace robosim::app
