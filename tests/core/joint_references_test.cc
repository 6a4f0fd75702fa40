#include "core/joint_references.h"

#include <gtest/gtest.h>

#include "core/trajectory.h"

namespace robosim::core {
namespace {

TEST(SinusoidReference, DerivativesMatchCentralDifferences) {
  const SinusoidReference r(Eigen::Vector2d(0.1, 0.3), {{0, 1.5, 1.0, 0}, {0, 0.6, 2.7, 0.5}, {1, 0.7, 1.9, 0.2}});
  Eigen::VectorXd x(2), xd(2), xdd(2), a(2), b(2), unused(2);
  const double h = 1e-5;
  for (double t = 0; t < 10; t += 0.37) {
    r.evaluate(t, x, xd, xdd);
    r.evaluate(t + h, a, unused, unused);
    r.evaluate(t - h, b, unused, unused);
    EXPECT_LT((xd - (a - b) / (2 * h)).norm(), 1e-8);
    EXPECT_LT((xdd - (a - 2 * x + b) / (h * h)).norm(), 1e-4);
  }
  r.evaluate(0, x, xd, xdd);
  EXPECT_NEAR(x[0], 0.1 + 0.6 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(x[1], 0.3 + 0.7 * std::sin(0.2), 1e-15);
}

TEST(SinusoidReference, RejectsBadTerms) {
  EXPECT_THROW(SinusoidReference(Eigen::Vector2d::Zero(), {{2, 1, 1, 0}}), TrajectoryError);
  EXPECT_THROW(SinusoidReference(Eigen::Vector2d::Zero(), {{0, NAN, 1, 0}}), TrajectoryError);
}

TEST(ConstantReference, IsAtRest) {
  const ConstantReference r(Eigen::Vector3d(1, 2, 3));
  Eigen::VectorXd x(3), xd(3), xdd(3);
  r.evaluate(7.5, x, xd, xdd);
  EXPECT_EQ(x, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(xd.isZero() && xdd.isZero());
  EXPECT_TRUE(r.breakpoints().empty());
}

}  // namespace
}  // namespace robosim::core
