// The runs of a sweep on threads of this process: each worker takes the next index not yet taken
// (dynamic assignment: a slow run does not hold up the others) and runs it on its own Runner, with
// its own mjModel and mjData.
#pragma once

#include <functional>

#include "sweep/sweep_run.h"

namespace robosim::sweep {

struct PoolCallbacks {
  std::function<bool(long index)> skip;        // already done (--resume)
  std::function<RunRow(long index)> run;       // makes the run; never throws
  std::function<void(const RunRow& row)> done; // called one at a time, in the order runs finish
  std::function<bool()> stop;                  // polled before each run: true takes no more
  // MPI only, on rank 0: the runs handed to another rank whose rows never came back (the sweep was
  // stopped, or that rank died), so that the sweep can say which runs --resume will make again.
  std::function<void(const std::vector<long>& indices)> unreturned;
};

// Runs indices [first, end) on `jobs` threads (1: the calling thread only).
void runOnThreads(long first, long end, int jobs, const PoolCallbacks& cb);

}  // namespace robosim::sweep
