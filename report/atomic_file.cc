#include "report/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace robosim::report {
namespace {

std::string temporaryOf(const std::filesystem::path& path) { return path.string() + ".tmp-" + std::to_string(::getpid()); }

// The temporary file, made for this write: never an entry that was there (a planted link included).
int makeTemporary(const std::filesystem::path& path, const std::string& tmp) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd >= 0) return fd;
  if (errno == EEXIST) {
    throw std::runtime_error(path.string() + ": cannot be written (" + tmp + " is already there, not made by this " +
                             "process: robosim does not follow or replace it; move it away)");
  }
  throw std::runtime_error(path.string() + ": cannot be written (" + std::strerror(errno) + ")");
}

void renameIntoPlace(const std::filesystem::path& path, const std::string& tmp) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(path.string() + ": cannot be written (" + reason + ")");
  }
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  const std::string tmp = temporaryOf(path);
  auto fail = [&](const std::string& file) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(file + ": cannot be written (" + reason + ")");
  };
  FILE* f = ::fdopen(makeTemporary(path, tmp), "wb");
  if (!f) fail(path.string());
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
  const int saved = errno;
  if (std::fclose(f) != 0 || !written) {
    if (!written) errno = saved;
    fail(path.string());
  }
  renameIntoPlace(path, tmp);
}

void writeThroughTemporary(const std::filesystem::path& path, const std::function<void(const std::string&)>& write) {
  const std::string tmp = temporaryOf(path);
  ::close(makeTemporary(path, tmp));
  try {
    write(tmp);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  renameIntoPlace(path, tmp);
}

void requireRealFolder(const std::filesystem::path& dir) {
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT && ::mkdir(dir.c_str(), 0755) == 0) return;
    if (errno != EEXIST) throw std::runtime_error("cannot make the folder " + dir.string() + ": " + std::strerror(errno));
    if (::lstat(dir.c_str(), &st) != 0) throw std::runtime_error("cannot make the folder " + dir.string() + ": " + std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode)) {
    throw std::runtime_error("'" + dir.string() + "' is a symbolic link: robosim writes only inside its output folder and " +
                             "follows no link there; move it away, or choose another --out");
  }
  if (!S_ISDIR(st.st_mode)) throw std::runtime_error("'" + dir.string() + "' is in the way: a file where robosim writes a folder");
}

}  // namespace robosim::report
