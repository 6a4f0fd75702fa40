// The heap allocations made so far on the calling thread, as an executable that counts them reports
// them: robosim's binaries link app/allocation_hook.cc (malloc and its kin interposed), which
// installs its counter here at start. A program without one (a library user's) reads -1: unknown.
// The run reads it around a plug-in's compute() (controllers/guarded_controller.h).
#pragma once

namespace robosim::core {

using AllocationCounter = long (*)();

void installAllocationCounter(AllocationCounter counter);
// -1 when no counter is installed.
long allocationsOnThisThread();

}  // namespace robosim::core
