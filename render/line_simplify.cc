#include "render/line_simplify.h"

#include <algorithm>

namespace robosim::render {

double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

std::vector<size_t> simplifiedLine(const std::vector<Eigen::Vector3d>& p, double tol_m, size_t max_segments) {
  const size_t n = p.size();
  if (n <= 1) return std::vector<size_t>(n, 0);
  max_segments = std::max<size_t>(1, max_segments);
  std::vector<size_t> thin;
  const size_t stride = std::max<size_t>(1, (n - 1 + 4 * max_segments - 1) / (4 * max_segments));
  for (size_t i = 0; i + 1 < n; i += stride) thin.push_back(i);
  thin.push_back(n - 1);
  std::vector<size_t> kept{thin.front()};
  // Greedy: each segment reaches as far as the points it skips stay within tol_m of it.
  size_t anchor = 0;  // in thin
  for (size_t k = anchor + 2; k < thin.size(); ++k) {
    bool within = true;
    for (size_t j = anchor + 1; j < k && within; ++j) within = distanceToSegment(p[thin[j]], p[thin[anchor]], p[thin[k]]) <= tol_m;
    if (!within) {
      anchor = k - 1;
      kept.push_back(thin[anchor]);
    }
  }
  kept.push_back(thin.back());
  if (kept.size() - 1 <= max_segments) return kept;
  std::vector<size_t> capped;
  const size_t step = (kept.size() - 1 + max_segments - 1) / max_segments;
  for (size_t i = 0; i + 1 < kept.size(); i += step) capped.push_back(kept[i]);
  capped.push_back(kept.back());
  return capped;
}

}  // namespace robosim::render
