#include "tests/support/alloc_counter.h"

#include "core/allocation_count.h"

// The counting itself is the binaries' (app/allocation_hook.cc, linked into this test too): malloc
// and its kin interposed, one count per thread.
namespace robosim::test {
AllocationCounter::AllocationCounter() : start_(core::allocationsOnThisThread()) {}
AllocationCounter::~AllocationCounter() = default;
long AllocationCounter::count() const { return core::allocationsOnThisThread() - start_; }
}  // namespace robosim::test
