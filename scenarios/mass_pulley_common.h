// What the two mass-pulley scenarios (seed 000 ex. 3) share: the tolerance the rigid cable allows,
// and the scene. The rigid cable of models/mass_pulley_rigid.xml is a stiff but soft equality
// drop = theta: the ideal rigid motion holds to the order of the cable's own violation, which each
// run measures.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "scenarios/run.h"
#include "scenarios/visuals.h"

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

// The smallest tension of the rigid cable over the run, M (g0 - theta''), theta'' by central
// differences of the logged velocity: negative where the bilateral cable of the exercise pushes.
inline double minCableTension(const Run& run, double M, double g0) {
  const auto v = run.series("theta_dot"), trial = run.series("trial");
  const double h = run.settings().dt_s;
  double T = INFINITY;
  for (size_t k = 1; k + 1 < v.size(); ++k) {
    if (trial[k - 1] != trial[k + 1]) continue;
    T = std::min(T, M * (g0 - (v[k + 1] - v[k - 1]) / (2 * h)));
  }
  return T;
}

// The mass-pulley from the front, with a post where B's front face (0.15 m ahead of its centre,
// which starts at x = 0) stands once theta = theta_d, and the HUD items of the scenario.
inline Visuals massPulleyScene(double theta_d, std::vector<HudItem> hud) {
  Visuals v;
  v.lines = {{{Eigen::Vector3d(theta_d + 0.15, -0.14, 0.0), Eigen::Vector3d(theta_d + 0.15, -0.14, 0.32)}}};
  v.hud = std::move(hud);
  v.view = View::kFront;
  v.frame_points = {Eigen::Vector3d(-0.4, 0, 0.3), Eigen::Vector3d(1.5, 0, -1.9)};
  return v;
}

}  // namespace robosim::scenarios
