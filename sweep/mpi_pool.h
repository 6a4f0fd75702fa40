// The runs of a sweep across MPI ranks (mpirun, srun), with threads within each rank: rank 0 hands
// out the runs one at a time as workers ask (dynamic assignment: a slow run idles no one) to its own
// threads and to the other ranks, and gathers every row; the other ranks run what they are given and
// send the rows back. Only rank 0 writes. Built with Open MPI (ROBOSIM_MPI, on by default).
#pragma once

#include "sweep/thread_pool.h"

namespace robosim::sweep {

// True when this process is one of several ranks started by mpirun or srun (their environment says
// so); a sweep started alone does not initialize MPI at all.
bool startedAsMpiRanks();

// MPI_Init_thread (funneled: only the calling thread talks MPI) and MPI_Finalize.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Every rank's result of `ok` (false anywhere: false), so that all ranks refuse bad input together.
  bool allAgree(bool ok) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Runs indices [0, n) over every rank, `jobs` threads each. On rank 0 cb.skip, cb.done and cb.stop
// apply (done on the calling thread, for its own rows and the other ranks'); elsewhere cb.run only.
void runOnMpiRanks(const MpiSession& mpi, long n, int jobs, const PoolCallbacks& cb);

}  // namespace robosim::sweep
