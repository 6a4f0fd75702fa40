#include "scenarios/envelope.h"

#include <cmath>

namespace robosim::scenarios {

double envelopeRate(const std::vector<double>& t, const std::vector<double>& e, double t_from, int windows) {
  if (t.empty() || windows < 2) return NAN;
  const double t_end = t.back(), w = (t_end - t_from) / windows;
  if (!(w > 0)) return NAN;
  std::vector<double> peak(windows, 0.0), at(windows, 0.0);
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t_from) continue;
    const int i = std::min(windows - 1, static_cast<int>((t[k] - t_from) / w));
    if (std::abs(e[k]) > peak[i]) {
      peak[i] = std::abs(e[k]);
      at[i] = t[k];
    }
  }
  // Regress ln(peak) on the time of each peak.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < windows; ++i) {
    if (!(peak[i] > 0)) continue;
    const double x = at[i], y = std::log(peak[i]);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  if (n < 2) return NAN;
  const double den = n * sxx - sx * sx;
  return den > 0 ? (n * sxy - sx * sy) / den : NAN;
}

}  // namespace robosim::scenarios
