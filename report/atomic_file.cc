#include "report/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace robosim::report {

void writeFileAtomically(const std::filesystem::path& path, const std::string& content) {
  const std::string tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  auto fail = [&](const std::string& file) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error(file + ": cannot be written (" + reason + ")");
  };
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(path.string());
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
  const int saved = errno;
  if (std::fclose(f) != 0 || !written) {
    if (!written) errno = saved;
    fail(path.string());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(path.string());
}

}  // namespace robosim::report
