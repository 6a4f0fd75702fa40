// The heap a long sweep needs. glibc caches small freed blocks per thread (tcache, fastbins); between
// the runs of a sweep those blocks stay allocated, scattered over the heap, so the large blocks a run
// frees (its logs, its reruns', its mjData) cannot merge, and the next run takes fresh memory from the
// system and faults it in: a 300-run sweep of rp_task_frame_fl grew to 2.2 GB (9 MB a run), and 95 %
// of its page faults were memset() of new pages. With both caches off (and the thresholds of
// heap_settings.cc) the same sweep peaks at 114 MB and runs 1.5x faster (measured, docs/performance.md).
#pragma once

namespace robosim::sweep {

// The tcache can only be switched off when the process starts (GLIBC_TUNABLES), so this re-executes
// the program once (/proc/self/exe, the same argv and pid: under mpirun too, before MPI starts) with
// the caches off (glibc.malloc.tcache_count=0, mxfast=0, and the thresholds) — unless GLIBC_TUNABLES already sets
// tcache_count (the user's own choice, and the re-executed process). Returns when it does not
// re-execute (or cannot: then the sweep runs with glibc's defaults).
void useSweepHeap(char** argv);

}  // namespace robosim::sweep
