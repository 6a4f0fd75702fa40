// A drawn line goes through as few of its points as keep it within the tolerance of all of them.
#include <cmath>

#include <gtest/gtest.h>

#include "render/line_simplify.h"

namespace robosim::render {
namespace {

// Every point between two kept ones within tol_m of the segment joining them.
double worstSkipped(const std::vector<Eigen::Vector3d>& p, const std::vector<size_t>& kept) {
  double worst = 0;
  for (size_t k = 1; k < kept.size(); ++k) {
    for (size_t j = kept[k - 1] + 1; j < kept[k]; ++j) worst = std::max(worst, distanceToSegment(p[j], p[kept[k - 1]], p[kept[k]]));
  }
  return worst;
}

TEST(SimplifiedLine, AStraightLineIsOneSegment) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 200; ++i) p.emplace_back(0.01 * i, 0.02 * i, 0.5);
  const auto kept = simplifiedLine(p, 1e-6, 60);
  EXPECT_EQ(kept, (std::vector<size_t>{0, 200}));
}

TEST(SimplifiedLine, ACircleStaysWithinTheToleranceWithTheSegmentsItNeeds) {
  // 240 points on a circle of radius 1 m, d = 2 pi / 240 apart: a segment over k steps leaves the
  // point j steps along at cos((k/2 - j) d) - cos(k d / 2) m from it, at most cos(d/2) - cos(3d/2) =
  // 0.00069 m for k = 3 and 1 - cos(2d) = 0.00137 m for k = 4. With 1e-3 m, every segment spans 3 steps:
  // 80 segments (the budget, 100, not reached).
  std::vector<Eigen::Vector3d> p;
  const int n = 240;
  for (int i = 0; i <= n; ++i) p.emplace_back(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0);
  const auto kept = simplifiedLine(p, 1e-3, 100);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), size_t(n));
  EXPECT_LE(worstSkipped(p, kept), 1e-3);
  EXPECT_EQ(kept.size() - 1, 80u);
}

// 2001 points (a half turn of radius 1 m): thinned to every 9th (241 at most for a budget of 60),
// then kept where the thinned ones stray 1e-3 m from the segments: every kept index is a thinned one,
// every thinned point between two kept ones lies within the tolerance.
TEST(SimplifiedLine, ALongLineIsThinnedThenKeptWithinTheTolerance) {
  std::vector<Eigen::Vector3d> p;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) p.emplace_back(std::cos(M_PI * i / n), std::sin(M_PI * i / n), 0);
  const auto kept = simplifiedLine(p, 1e-3, 60);
  const size_t stride = 9;  // ceil(2000 / 240)
  ASSERT_GE(kept.size(), 2u);
  EXPECT_LE(kept.size() - 1, 60u);
  for (size_t i = 0; i + 1 < kept.size(); ++i) EXPECT_EQ(kept[i] % stride, 0u) << kept[i];
  EXPECT_EQ(kept.back(), size_t(n));
  double worst = 0;
  for (size_t k = 1; k < kept.size(); ++k) {
    for (size_t j = kept[k - 1] + stride - kept[k - 1] % stride; j < kept[k]; j += stride) {
      worst = std::max(worst, distanceToSegment(p[j], p[kept[k - 1]], p[kept[k]]));
    }
  }
  EXPECT_LE(worst, 1e-3);
  EXPECT_GT(kept.size() - 1, 20u) << "a half turn within 1 mm takes more than 20 chords";
}

TEST(SimplifiedLine, TheBudgetCapsTheSegmentsAndLongLinesAreThinnedFirst) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 10000; ++i) p.emplace_back(std::cos(0.01 * i), std::sin(0.01 * i), 0);  // 16 turns
  const auto kept = simplifiedLine(p, 1e-9, 60);
  EXPECT_LE(kept.size() - 1, 60u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 10000u);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_EQ(simplifiedLine({Eigen::Vector3d(1, 2, 3)}, 1e-3, 60), (std::vector<size_t>{0}));
}

}  // namespace
}  // namespace robosim::render
