#include "core/allocation_count.h"

#include <atomic>

namespace robosim::core {
namespace {
std::atomic<AllocationCounter> g_counter{nullptr};
}  // namespace

void installAllocationCounter(AllocationCounter counter) { g_counter.store(counter); }

long allocationsOnThisThread() {
  const AllocationCounter c = g_counter.load(std::memory_order_relaxed);
  return c ? c() : -1;
}

}  // namespace robosim::core
