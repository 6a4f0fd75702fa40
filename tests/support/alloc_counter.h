// Counts the heap allocations of the calling thread (malloc, calloc, realloc and everything built
// on them: operator new, Eigen, MuJoCo) since the counter was made.
#pragma once

namespace robosim::test {

class AllocationCounter {
 public:
  AllocationCounter();   // starts counting
  ~AllocationCounter();
  long count() const;

 private:
  long start_;
};

}  // namespace robosim::test
