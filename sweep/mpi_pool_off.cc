// A build without MPI (-DROBOSIM_MPI=OFF): a sweep never sees itself as one of several ranks.
#include <stdexcept>

#include "sweep/mpi_pool.h"

namespace robosim::sweep {

bool startedAsMpiRanks() { return false; }

MpiSession::MpiSession(int*, char***) {
  throw std::runtime_error("this robosim was built without MPI (-DROBOSIM_MPI=OFF): run the sweep without mpirun");
}
MpiSession::~MpiSession() = default;
bool MpiSession::allAgree(bool ok) const { return ok; }
void runOnMpiRanks(const MpiSession&, long, int, const PoolCallbacks&) {
  throw std::logic_error("runOnMpiRanks without MPI");
}

}  // namespace robosim::sweep
