#include "core/bounded_file.h"

#include <fcntl.h>
#include <linux/magic.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace robosim::core {
namespace {

struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "a special file";
}

}  // namespace

std::string byteSize(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KB";
  return std::to_string(bytes) + " bytes";
}

std::string readBoundedFile(const std::string& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO with no writer, or a device, returns at once (and reads that would
  // wait fail with EAGAIN, below); on a regular file it changes nothing.
  Descriptor f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (f.fd < 0) {
    if (errno == ENOENT) throw FileReadError("no such file");
    throw FileReadError(std::string("cannot be opened: ") + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw FileReadError(std::string("cannot be read: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw FileReadError(kindOf(st.st_mode) + ", not a regular file");
  // The kernel's files under /proc and /sys say "regular, 0 bytes" and are not data: /proc/kmsg
  // blocks (and a read takes its messages from the system log), /proc/self/mem fails. Never read.
  struct statfs where {};
  if (::fstatfs(f.fd, &where) == 0 && (where.f_type == PROC_SUPER_MAGIC || where.f_type == SYSFS_MAGIC)) {
    throw FileReadError("a file of the kernel's (/proc or /sys), not a file of data");
  }
  if (st.st_size < 0 || static_cast<unsigned long long>(st.st_size) > max_bytes) {
    throw FileReadError("larger than " + byteSize(max_bytes) + " (" + std::to_string(st.st_size) + " bytes)");
  }
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd, buffer, sizeof(buffer));
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) throw FileReadError("cannot be read without waiting (not a file of data)");
      throw FileReadError(std::string("cannot be read: ") + std::strerror(errno));
    }
    // A file whose size said less (a /proc file says 0) is still read no further than the bound.
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) throw FileReadError("larger than " + byteSize(max_bytes));
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace robosim::core
