// The rigid cable of models/mass_pulley_rigid.xml is a stiff but soft equality drop = theta: the
// ideal rigid motion of seed 000 ex. 3 holds to the order of the cable's own violation, which each
// run measures. Shared by the mass-pulley scenarios.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "scenarios/run.h"

namespace robosim::scenarios {

struct RigidCableTolerance {
  double tol;       // [m] on theta
  std::string how;  // for a check's source
};

// 10x the largest |drop - theta| of the run (0 for a model without the joint 'drop').
inline RigidCableTolerance rigidCableTolerance(const Run& run) {
  if (!run.log().hasColumn("drop")) return {0, "the elastic cable's model is exact"};
  const auto th = run.series("theta"), drop = run.series("drop");
  double violation = 0;
  for (size_t k = 0; k < th.size(); ++k) violation = std::max(violation, std::abs(drop[k] - th[k]));
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.3g", violation);
  return {10 * violation, std::string("tolerance: 10x the rigid cable's largest violation |drop - theta| = ") + buf + " m"};
}

}  // namespace robosim::scenarios
