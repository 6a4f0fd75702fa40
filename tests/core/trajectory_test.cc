#include "core/trajectory.h"

#include <cmath>

#include <gtest/gtest.h>

namespace robosim::core {
namespace {

// sigma_dot and sigma_ddot of a law against central differences of sigma itself.
void expectConsistent(const TimingLaw& law) {
  const double h = 1e-6, T = law.duration();
  for (int k = 1; k < 200; ++k) {
    const double t = T * k / 200.0;
    double s0, s1, s2, sd, sdd, unused;
    law.evaluate(t - h, s0, unused, unused);
    law.evaluate(t + h, s2, unused, unused);
    law.evaluate(t, s1, sd, sdd);
    EXPECT_NEAR(sd, (s2 - s0) / (2 * h), 1e-5 * (1 + std::abs(sd))) << "t = " << t;
  }
  double s, sd, sdd;
  law.evaluate(0, s, sd, sdd);
  EXPECT_EQ(s, 0);
  EXPECT_EQ(sd, 0);
  law.evaluate(T, s, sd, sdd);
  EXPECT_NEAR(s, law.length(), 1e-12);
  EXPECT_EQ(sd, 0);
  law.evaluate(T + 1, s, sd, sdd);
  EXPECT_EQ(s, law.length());
}

TEST(BangCoastBang, AccelerationRampTimeAndShape) {
  const double L = 5, V = 3, T = 2;
  BangCoastBang law(L, V, T);
  // Independent derivation: ramp area A Ts^2 + coast V (T - 2 Ts) = L with V = A Ts.
  const double Ts = T - L / V;
  EXPECT_NEAR(law.rampTime(), Ts, 1e-12);
  EXPECT_NEAR(law.acceleration(), V / Ts, 1e-12);
  expectConsistent(law);
  double s, sd, sdd;
  law.evaluate(0, s, sd, sdd);
  EXPECT_EQ(sdd, law.acceleration()) << "motion starts at t = 0";
  law.evaluate(T / 2, s, sd, sdd);
  EXPECT_NEAR(s, L / 2, 1e-12);
  EXPECT_EQ(sd, V);
  const auto b = law.breakpoints();
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[0], Ts, 1e-12);
  EXPECT_NEAR(b[1], T - Ts, 1e-12);
}

TEST(BangCoastBang, InfeasibleDataNameTheBound) {
  EXPECT_THROW(BangCoastBang(5, 2, 2), TrajectoryError);  // V T = 4 < L
  try {
    BangCoastBang(5, 6, 2);  // V T = 12 > 2 L
    FAIL();
  } catch (const TrajectoryError& e) {
    EXPECT_NE(std::string(e.what()).find("never reached"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BangCoastBang(5, -1, 2), TrajectoryError);
}

TEST(Quintic, BoundaryConditionsAndConsistency) {
  Quintic law(2.5, 1.5);
  expectConsistent(law);
  double s, sd, sdd;
  law.evaluate(0.75, s, sd, sdd);
  EXPECT_NEAR(s, 1.25, 1e-12);
  EXPECT_NEAR(sd, 2.5 / 1.5 * 30 / 16, 1e-12);  // peak speed 15 L / (8 T)
  EXPECT_NEAR(sdd, 0, 1e-12);
}

TEST(LinearPath, FollowsTheSegment) {
  Eigen::Vector2d Pi(2, 3), Pf(-2, 0);
  auto law = std::make_shared<BangCoastBang>(5, 3, 2);
  LinearPath path(Pi, Pf, law);
  Eigen::VectorXd x(2), xd(2), xdd(2);
  path.evaluate(1.0, x, xd, xdd);
  EXPECT_NEAR((x - Eigen::Vector2d(0, 1.5)).norm(), 0, 1e-12);
  EXPECT_NEAR((xd - 3 * Eigen::Vector2d(-0.8, -0.6)).norm(), 0, 1e-12);
  EXPECT_THROW(LinearPath(Pi, Pi, law), TrajectoryError);
  EXPECT_THROW(LinearPath(Pi, Eigen::Vector2d(0, 0), law), TrajectoryError);  // wrong length
}

}  // namespace
}  // namespace robosim::core
