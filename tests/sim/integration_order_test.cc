// Stateful controllers keep RK4's fourth order: the controller state (a PID's integral, an
// adaptive estimate) is integrated together with the plant, so halving dt divides the error by
// about 16. Both plants have a closed-form answer (linear closed loops, matrix exponential).
#include <cmath>

#include <gtest/gtest.h>

#include "controllers/constant_load_regressor.h"
#include "controllers/pid.h"
#include "controllers/slotine_li.h"
#include "core/joint_references.h"
#include "scenarios/reference/linear_system.h"
#include "sim/model_loader.h"
#include "sim/simulation.h"

namespace robosim::sim {
namespace {

using Vec = Eigen::VectorXd;
constexpr double kMass = 2, kG = 9.81;

// A block on a vertical rail under gravity: m q'' = tau - m g.
std::string sliderXml(double g) {
  return "<mujoco><option gravity=\"0 0 " + std::to_string(-g) +
         "\"/><worldbody><body name=\"block\"><joint name=\"z\" type=\"slide\" axis=\"0 0 1\"/>"
         "<geom type=\"box\" size=\"0.1 0.1 0.1\" contype=\"0\" conaffinity=\"0\"/><inertial pos=\"0 0 0\" mass=\"2\" "
         "diaginertia=\"1 1 1\"/></body></worldbody></mujoco>";
}

// PID on the slider: state (q, q', z), z' = qd - q; the closed loop is linear.
double pidError(double dt) {
  const double KP = 60, KD = 20, KI = 30, qd = 0.5, T = 2;
  auto m = loadModelFromString(sliderXml(kG));
  controllers::PidParams p;
  p.joints = {"z"};
  p.kp = Vec::Constant(1, KP);
  p.kd = Vec::Constant(1, KD);
  p.ki = Vec::Constant(1, KI);
  p.reference = std::make_shared<core::ConstantReference>(Vec::Constant(1, qd));
  controllers::Pid pid(p);
  SimulationOptions o;
  o.dt_s = dt;
  Simulation sim(m.get(), nullptr, pid, o);
  sim.startTrial(Vec::Zero(1), Vec::Zero(1));
  for (long k = 0; k < std::lround(T / dt); ++k) sim.step();
  Eigen::Matrix3d A;
  A << 0, 1, 0, -KP / kMass, -KD / kMass, KI / kMass, -1, 0, 0;
  const Eigen::Vector3d b(0, (KP * qd - kMass * kG) / kMass, qd);
  const Vec x = reference::affineResponse(A, b, Vec::Zero(3), T);
  return std::max(std::abs(sim.data()->qpos[0] - x[0]), std::abs(sim.controllerState()[0] - x[2]));
}

// Slotine-Li with an unknown constant load (the weight m g) on the slider, the controller's model
// being the slider without gravity: with e = qd - q, s = e' + lambda e, rho~ = m g - rho_hat,
//   e' = s - lambda e,   m s' = rho~ - KD s,   rho~' = -gamma s,
// linear whatever the reference.
double adaptiveError(double dt) {
  const double KP = 40, KD = 10, gamma = 30, T = 2, lambda = KP / KD;
  auto plant = loadModelFromString(sliderXml(kG));
  auto nominal = loadModelFromString(sliderXml(0));
  controllers::SlotineLiParams p;
  p.kp = Vec::Constant(1, KP);
  p.kd = Vec::Constant(1, KD);
  p.gamma = Eigen::MatrixXd::Constant(1, 1, gamma);
  p.reference = std::make_shared<core::SinusoidReference>(Vec::Constant(1, 0.1),
                                                           std::vector<core::SinusoidReference::Term>{{0, 0.3, 3.0, 0.4}});
  p.regressor = std::make_shared<controllers::ConstantLoadRegressor>(1);
  controllers::SlotineLi c(p);
  SimulationOptions o;
  o.dt_s = dt;
  Simulation sim(plant.get(), nominal.get(), c, o);
  sim.startTrial(Vec::Zero(1), Vec::Zero(1));
  for (long k = 0; k < std::lround(T / dt); ++k) sim.step();
  Vec x0(3), qd0(1), vd0(1), ad0(1), qdT(1), vdT(1), adT(1);
  p.reference->evaluate(0, qd0, vd0, ad0);
  x0 << qd0[0], vd0[0] + lambda * qd0[0], kMass * kG;  // q(0) = q'(0) = 0, rho_hat(0) = 0
  Eigen::Matrix3d A;
  A << -lambda, 1, 0, 0, -KD / kMass, 1 / kMass, 0, -gamma, 0;
  const Vec x = reference::affineResponse(A, Vec::Zero(3), x0, T);
  p.reference->evaluate(T, qdT, vdT, adT);
  const double q_cf = qdT[0] - x[0], rho_hat_cf = kMass * kG - x[2];
  return std::max(std::abs(sim.data()->qpos[0] - q_cf), std::abs(sim.controllerState()[0] - rho_hat_cf));
}

void expectFourthOrder(double (*error)(double), const char* what) {
  const double e1 = error(0.04), e2 = error(0.02), e3 = error(0.01);
  EXPECT_GT(e3, 1e-12) << what << ": errors must stay above round-off for the ratio to mean anything";
  EXPECT_NEAR(e1 / e2, 16, 3) << what << " at dt = 0.04, 0.02: " << e1 << ", " << e2;
  EXPECT_NEAR(e2 / e3, 16, 3) << what << " at dt = 0.02, 0.01: " << e2 << ", " << e3;
}

TEST(IntegrationOrder, PidWithItsIntegralAsStateIsFourthOrder) { expectFourthOrder(pidError, "PID"); }

TEST(IntegrationOrder, AdaptiveLawWithItsEstimateAsStateIsFourthOrder) {
  expectFourthOrder(adaptiveError, "Slotine-Li");
}

}  // namespace
}  // namespace robosim::sim
