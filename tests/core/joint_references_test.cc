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

// v_first, then v_second after a quintic blend; x_d its integral from x_start (zero by default).
TEST(BlendedVelocityReference, IntegratesItsVelocityFromTheStart) {
  const Eigen::Vector3d v1(0.3, -0.2, 0.1), v2(0, 0, 0), x_start(1, 2, 3);
  const BlendedVelocityReference from_zero(v1, v2, 0.2, 0.1), from_start(v1, v2, 0.2, 0.1, x_start);
  Eigen::VectorXd x(3), xd(3), xdd(3), a(3), b(3), unused(3);
  const double h = 1e-5;
  for (double t = 0.003; t < 0.6; t += 0.013) {
    from_start.evaluate(t, x, xd, xdd);
    from_start.evaluate(t + h, a, unused, unused);
    from_start.evaluate(t - h, b, unused, unused);
    EXPECT_LT((xd - (a - b) / (2 * h)).norm(), 1e-8) << t;  // central differences: h^2 x''' / 6
    Eigen::VectorXd x0(3);
    from_zero.evaluate(t, x0, unused, unused);
    EXPECT_LT((x - x0 - x_start).norm(), 1e-15) << t;
  }
  from_start.evaluate(0, x, xd, xdd);
  EXPECT_EQ(x, Eigen::VectorXd(x_start));
  EXPECT_EQ(xd, Eigen::VectorXd(v1));
  from_start.evaluate(0.2 + 0.1, x, xd, xdd);  // the blend's end: v_second, x = x_start + v1 (t_switch + t_blend / 2)
  EXPECT_LT((xd - v2).norm(), 1e-15);
  EXPECT_LT((x - (x_start + v1 * (0.2 + 0.05))).norm(), 1e-15);
  EXPECT_THROW(BlendedVelocityReference(v1, v2, 0.2, 0.1, Eigen::Vector2d(1, 2)), TrajectoryError);
  EXPECT_THROW(BlendedVelocityReference(v1, v2, 0.2, 0.1, Eigen::Vector3d(NAN, 0, 0)), TrajectoryError);
  EXPECT_THROW(BlendedVelocityReference(v1, v2, 0.2, 0), TrajectoryError);
}

}  // namespace
}  // namespace robosim::core
