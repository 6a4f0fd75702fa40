// The hand-derived mass-pulley loops: their matrices against the equations of motion written
// out here, their characteristic polynomials against the matrices' eigenvalues, and the
// steady-state argument of seed 000 ex. 3.
#include "scenarios/reference/mass_pulley.h"

#include <gtest/gtest.h>

#include "scenarios/reference/linear_system.h"

namespace robosim::reference::mass_pulley {
namespace {

const Plant kRigid{2, 1, 9.81, 0}, kElastic{2, 1, 9.81, 200};

double maxRootMismatch(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  double worst = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double best = INFINITY;
    for (Eigen::Index j = 0; j < b.size(); ++j) best = std::min(best, std::abs(a[i] - b[j]));
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(MassPulley, LoopsFollowTheEquationsOfMotion) {
  // Rigid PID at a state: (B + M) theta'' = M g0 + F, F = KP e - KD theta' + KI z.
  const LinearLoop pid = pidRigid(kRigid, 60, 20, 30, 0.5);
  const Eigen::Vector3d x(0.1, -0.3, 0.2);
  const Eigen::Vector3d xd = pid.A * x + pid.b;
  const double F = 60 * (0.5 - 0.1) - 20 * -0.3 + 30 * 0.2;
  EXPECT_NEAR(xd[1], (1 * 9.81 + F) / 3, 1e-12);
  EXPECT_NEAR(xd[2], 0.5 - 0.1, 1e-15);
  // Elastic PD + feedforward: B theta'' + K (theta - q) = F, M q'' + K (q - theta) - M g0 = 0.
  const LinearLoop el = pdFeedforward(kElastic, 50, 20, 0.5, -3);
  const Eigen::Vector4d y(0.1, 0.2, 0.3, -0.4);
  const Eigen::Vector4d yd = el.A * y + el.b;
  const double Fe = 50 * (0.5 - 0.1) - 20 * 0.3 - 3;
  EXPECT_NEAR(2 * yd[2] + 200 * (0.1 - 0.2), Fe, 1e-12);
  EXPECT_NEAR(1 * yd[3] + 200 * (0.2 - 0.1) - 9.81, 0, 1e-12);
}

TEST(MassPulley, CharacteristicPolynomialsHaveTheLoopsEigenvalues) {
  for (double KI : {30.0, 0.5}) {
    const LinearLoop L = pidRigid(kRigid, 60, 20, KI, 0.5);
    EXPECT_LT(maxRootMismatch(polynomialRoots(pidCharacteristic(kRigid, 60, 20, KI)), L.A.eigenvalues()), 1e-9);
  }
  for (const Plant& p : {kRigid, kElastic}) {
    const LinearLoop L = pdFeedforward(p, 50, 20, 0.5, 0);
    EXPECT_LT(maxRootMismatch(polynomialRoots(pdCharacteristic(p, 50, 20)), L.A.eigenvalues()), 1e-9);
  }
  EXPECT_DOUBLE_EQ(routhMargin(kRigid, 60, 20, 30), 60 - 3.0 * 30 / 20);
}

TEST(MassPulley, TheSteadyStateArgumentConvergesInTwoIterations) {
  for (double KP : {5.0, 50.0, 500.0}) {
    const IlcSequence s = ilcSteadyStates(kElastic, KP, KP, 0.5, 4);
    EXPECT_NEAR(s.theta[0], 0.5 + 9.81 / KP, 1e-12);
    EXPECT_NEAR(s.v[0], -9.81, 1e-12);
    EXPECT_NEAR(s.theta[1], 0.5, 1e-14);
  }
  // Long trials reach it; each finite trial stops short of it.
  const IlcSequence longer = ilcTrials(kRigid, 50, 20, 50, 0.5, 30, Eigen::Vector2d::Zero(), 2);
  EXPECT_NEAR(longer.theta[1], 0.5, 1e-12);
  const IlcSequence shorter = ilcTrials(kRigid, 50, 20, 50, 0.5, 1, Eigen::Vector2d::Zero(), 2);
  EXPECT_GT(std::abs(shorter.theta[1] - 0.5), 1e-4);
}

}  // namespace
}  // namespace robosim::reference::mass_pulley
