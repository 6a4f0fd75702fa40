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

double displacement(const Profile& pr, double dq, double A, double k, double t) {
  const double L = std::abs(dq), sign = dq < 0 ? -1 : 1;
  if (L == 0 || t <= 0) return 0;
  const double a = A / (k * k), Ta = k * pr.Ta, T = k * pr.T, V = pr.V_peak / k;
  double s;
  if (t >= T) s = L;
  else if (t < Ta) s = 0.5 * a * t * t;
  else if (t < T - Ta) s = 0.5 * a * Ta * Ta + V * (t - Ta);
  else s = L - 0.5 * a * (T - t) * (T - t);
  return sign * s;
}

}  // namespace robosim::reference::min_time
