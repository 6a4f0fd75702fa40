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

}  // namespace robosim::reference::min_time
