#include "sweep/heap_settings.h"

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace robosim::sweep {

namespace {
// The caches off; and, since setting a threshold turns glibc's adaptive ones off, large blocks
// (a run's logs) from the heap rather than mmap() (to 32 MB, the most the tunable allows), and free
// memory kept in the heap (to 1 GB) rather than handed back after every run: either one alone made
// the sweep slower than before, in system time (page faults and, under Open MPI, its munmap hooks).
constexpr const char* kSweepTunables =
    "glibc.malloc.tcache_count=0:glibc.malloc.mxfast=0:glibc.malloc.mmap_threshold=33554432:"
    "glibc.malloc.trim_threshold=1073741824";
}  // namespace

void useSweepHeap(char** argv) {
  const char* current = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = current ? current : "";
  if (tunables.find("glibc.malloc.tcache_count") != std::string::npos) return;
  const std::string wanted = (tunables.empty() ? "" : tunables + ":") + kSweepTunables;
  if (setenv("GLIBC_TUNABLES", wanted.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not re-executed (no /proc): glibc's defaults, and the environment as it was.
  if (current) setenv("GLIBC_TUNABLES", current, 1);
  else unsetenv("GLIBC_TUNABLES");
}

}  // namespace robosim::sweep
