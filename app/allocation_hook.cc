// Counts the heap allocations of each thread of the process (malloc, calloc, realloc, the aligned
// allocators, and everything built on them: operator new, Eigen, MuJoCo), and installs the counter
// in core (core/allocation_count.h): a plug-in's compute() that allocates is then reported. Linked
// into the executables (an object library), never into a shared library: defining malloc in the
// executable interposes it for every library of the process, plug-ins loaded later included.
#include <cstddef>

#include "core/allocation_count.h"

namespace {
// Initial-exec TLS of the executable: reading it allocates nothing (a counter called from malloc).
thread_local long t_allocations = 0;
inline void note() { ++t_allocations; }
long count() { return t_allocations; }
}  // namespace

#if defined(__SANITIZE_ADDRESS__) || defined(__has_feature)
#if defined(__SANITIZE_ADDRESS__) || __has_feature(address_sanitizer)
#define ROBOSIM_ASAN 1
#endif
#endif

#if defined(ROBOSIM_ASAN)
// Under AddressSanitizer the allocator is the sanitizer's own and must not be interposed: it reports
// every allocation to a hook instead.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void onMalloc(const volatile void*, size_t) { note(); }
void onFree(const volatile void*) {}
[[maybe_unused]] const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree);
}  // namespace
#else
// glibc's own allocators, under the names it exports for exactly this.
extern "C" void* __libc_malloc(size_t);
extern "C" void* __libc_calloc(size_t, size_t);
extern "C" void* __libc_realloc(void*, size_t);
extern "C" void* __libc_memalign(size_t, size_t);

extern "C" void* malloc(size_t n) {
  note();
  return __libc_malloc(n);
}
extern "C" void* calloc(size_t n, size_t s) {
  note();
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, size_t n) {
  note();
  return __libc_realloc(p, n);
}
extern "C" int posix_memalign(void** out, size_t align, size_t n) {
  note();
  *out = __libc_memalign(align, n);
  return *out ? 0 : 12;  // ENOMEM
}
extern "C" void* aligned_alloc(size_t align, size_t n) {
  note();
  return __libc_memalign(align, n);
}
#endif

namespace {
[[maybe_unused]] const bool g_installed = (robosim::core::installAllocationCounter(&count), true);
}  // namespace
