// Minimum-time rest-to-rest motion of one joint under |q̇| <= V, |q̈| <= A, from the textbook
// formulas (seed 002 ex. 2): a cruise phase exists iff |Δq| > V^2/A;
//   bang-coast-bang: Ta = V/A, T = (|Δq| A + V^2) / (A V);   bang-bang: Ta = sqrt(|Δq|/A), T = 2 Ta,
//   peak speed |Δq| / Ta. Uniform time scaling by k = T'/T: speed / k, acceleration / k^2.
#pragma once

namespace robosim::reference::min_time {

struct Profile {
  bool bang_bang;
  double T, Ta, V_peak;  // [s], [s], [unit/s]
};

Profile minimumTime(double dq, double V, double A);

// The displacement at time t of the joint's profile stretched by k (k = 1: its own minimum time),
// from the phase formulas: A' = A/k^2, Ta' = k Ta, T' = k T; s = A' t^2 / 2 while accelerating,
// then cruising at V_peak/k, then s = |dq| - A' (T' - t)^2 / 2. Signed like dq.
double displacement(const Profile& profile, double dq, double A, double k, double t_s);

}  // namespace robosim::reference::min_time
