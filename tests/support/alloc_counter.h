// Counts heap allocations of this process (malloc, calloc, realloc and everything
// built on them: operator new, Eigen, MuJoCo) while a scope is active.
#pragma once

namespace robosim::test {

class AllocationCounter {
 public:
  AllocationCounter();   // starts counting
  ~AllocationCounter();  // stops
  long count() const;
};

}  // namespace robosim::test
