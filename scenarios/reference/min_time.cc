#include "scenarios/reference/min_time.h"

#include <cmath>

namespace robosim::reference::min_time {

Profile minimumTime(double dq, double V, double A) {
  const double L = std::abs(dq);
  if (L == 0) return {true, 0, 0, 0};  // the joint does not move
  if (L > V * V / A) return {false, (L * A + V * V) / (A * V), V / A, V};
  const double Ta = std::sqrt(L / A);
  return {true, 2 * Ta, Ta, L / Ta};
}

}  // namespace robosim::reference::min_time
