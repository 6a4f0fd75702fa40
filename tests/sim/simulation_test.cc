// Closed-loop stepping: integrators, control timing, velocity realizations, breakpoints,
// failures, a separate controller model and parallel runs.
#include "sim/simulation.h"

#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "sim/second_order_response.h"

namespace robosim::sim {
namespace {

using controllers::Command;
using controllers::CommandKind;
using controllers::Controller;
using controllers::Observation;
using Vec = Eigen::VectorXd;

// A 2 kg block on a frictionless horizontal rail: m q'' = tau.
std::string railXml(double mass_kg) {
  return "<mujoco><option gravity=\"0 0 -9.81\"/><worldbody><body name=\"block\">"
         "<joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/><geom type=\"box\" size=\"0.1 0.1 0.1\" contype=\"0\" "
         "conaffinity=\"0\"/><inertial pos=\"0 0 0\" mass=\"" +
         std::to_string(mass_kg) + "\" diaginertia=\"1 1 1\"/><site name=\"p\"/></body></worldbody></mujoco>";
}

class Pd final : public Controller {
 public:
  Pd(double kp, double kd) : kp_(kp), kd_(kd) {}
  std::string name() const override { return "pd"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  void reset(const Observation&) override { times.clear(); }
  void compute(const Observation& obs, Command& cmd) override {
    if (times.size() < times.capacity()) times.push_back(obs.t);
    last_M = obs.terms->M()(0, 0);
    cmd.value[0] = -kp_ * obs.q[0] - kd_ * obs.qd[0];
  }
  std::vector<double> times;
  double last_M = 0;

 private:
  double kp_, kd_;
};

SecondOrderResponse railResponse(double m, double kp, double kd, double q0, double qd0) {
  return SecondOrderResponse(kp / m, kd / m, q0, qd0);
}

double runPd(Integrator integ, double dt, double* final_q = nullptr) {
  auto m = loadModelFromString(railXml(2));
  Pd pd(8, 2);
  SimulationOptions o;
  o.dt_s = dt;
  o.integrator = integ;
  Simulation sim(m.get(), nullptr, "p", pd, o);
  sim.reset(Vec::Constant(1, 1.0), Vec::Constant(1, 0.5));
  const auto cf = railResponse(2, 8, 2, 1.0, 0.5);
  double err = 0;
  const long n = std::lround(2.0 / dt);
  for (long k = 0; k < n; ++k) {
    sim.step();
    err = std::max(err, std::abs(sim.data()->qpos[0] - cf.value(sim.time())));
  }
  if (final_q) *final_q = sim.data()->qpos[0];
  return err;
}

TEST(Simulation, ContinuousRk4IntegratesTheTrueClosedLoop) { EXPECT_LT(runPd(Integrator::kRK4, 1e-3), 1e-11); }

TEST(Simulation, EulerIsFirstOrder) {
  const double e1 = runPd(Integrator::kEuler, 2e-3), e2 = runPd(Integrator::kEuler, 1e-3);
  EXPECT_GT(e1, 1e-5);
  EXPECT_NEAR(e1 / e2, 2.0, 0.3);
}

TEST(Simulation, ContinuousRk4EvaluatesEveryStage) {
  auto m = loadModelFromString(railXml(2));
  Pd pd(8, 2);
  pd.times.reserve(64);
  Simulation sim(m.get(), nullptr, "p", pd, SimulationOptions{});
  sim.reset(Vec::Constant(1, 1.0), Vec::Zero(1));
  sim.step();
  ASSERT_EQ(pd.times.size(), 4u);
  EXPECT_DOUBLE_EQ(pd.times[0], 0.0);
  EXPECT_DOUBLE_EQ(pd.times[1], 0.0005);
  EXPECT_DOUBLE_EQ(pd.times[2], 0.0005);
  EXPECT_DOUBLE_EQ(pd.times[3], 0.001);
}

TEST(Simulation, SampledControlHoldsTheCommand) {
  auto m = loadModelFromString(railXml(2));
  Pd pd(8, 2);
  pd.times.reserve(1000);
  SimulationOptions o;
  o.timing = ControlTiming::kSampled;
  o.control_period_s = 0.01;
  Simulation sim(m.get(), nullptr, "p", pd, o);
  std::vector<double> commands;
  sim.setStepHook([&](const mjModel*, const mjData*, const Command& c) { commands.push_back(c.value[0]); });
  sim.reset(Vec::Constant(1, 1.0), Vec::Zero(1));
  for (int k = 0; k < 100; ++k) sim.step();
  EXPECT_EQ(pd.times.size(), 10u);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(commands[k], commands[k - k % 10]) << "step " << k;
  EXPECT_NE(commands[0], commands[10]);
}

class ConstantVelocity final : public Controller {
 public:
  explicit ConstantVelocity(double v) : v_(v) {}
  std::string name() const override { return "constant_velocity"; }
  CommandKind commandKind() const override { return CommandKind::kJointVelocity; }
  void reset(const Observation&) override {}
  void compute(const Observation&, Command& cmd) override { cmd.value[0] = v_; }

 private:
  double v_;
};

TEST(Simulation, IdealVelocityIsFollowedExactly) {
  auto m = loadModelFromString(railXml(2));
  ConstantVelocity c(0.3);
  Simulation sim(m.get(), nullptr, "p", c, SimulationOptions{});
  sim.reset(Vec::Constant(1, 0.1), Vec::Zero(1));
  for (int k = 0; k < 1000; ++k) sim.step();
  EXPECT_NEAR(sim.data()->qpos[0], 0.1 + 0.3 * 1.0, 1e-12);
  EXPECT_EQ(sim.data()->qvel[0], 0.3);
}

TEST(Simulation, ServoVelocityConvergesThroughTheDynamics) {
  auto m = loadModelFromString(railXml(2));
  ConstantVelocity c(0.3);
  SimulationOptions o;
  o.velocity = VelocityRealization::kServo;
  Simulation sim(m.get(), nullptr, "p", c, o);
  sim.reset(Vec::Constant(1, 0.1), Vec::Zero(1));
  sim.step();
  EXPECT_LT(sim.data()->qvel[0], 0.3 * 0.5) << "a real plant accelerates, it does not jump";
  for (int k = 0; k < 200; ++k) sim.step();
  // First-order servo: qd = v (1 - exp(-Kv t)).
  EXPECT_NEAR(sim.data()->qvel[0], 0.3 * (1 - std::exp(-200 * sim.time())), 1e-6);
}

// tau = m a_ref(t) with a_ref = 1 before t_b, 0 after: q(t) known in closed form.
class StepAcceleration final : public Controller {
 public:
  explicit StepAcceleration(double tb) : tb_(tb) {}
  std::string name() const override { return "step_acceleration"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  void reset(const Observation&) override {}
  void compute(const Observation& obs, Command& cmd) override { cmd.value[0] = obs.terms->M()(0, 0) * (obs.t < tb_ ? 1 : 0); }

 private:
  double tb_;
};

double stepAccelerationError(bool breakpoints) {
  const double tb = 0.3337777;
  auto m = loadModelFromString(railXml(2));
  StepAcceleration c(tb);
  Simulation sim(m.get(), nullptr, "p", c, SimulationOptions{});
  if (breakpoints) sim.setBreakpoints({tb});
  sim.reset(Vec::Zero(1), Vec::Zero(1));
  for (int k = 0; k < 1000; ++k) sim.step();
  const double exact = 0.5 * tb * tb + tb * (1.0 - tb);
  return std::abs(sim.data()->qpos[0] - exact);
}

TEST(Simulation, BreakpointsKeepRk4ExactAcrossAJump) {
  EXPECT_LT(stepAccelerationError(true), 1e-12);
  EXPECT_GT(stepAccelerationError(false), 1e-5) << "without the split RK4 smears the jump";
}

class NanController final : public Controller {
 public:
  std::string name() const override { return "nan"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  void reset(const Observation&) override {}
  void compute(const Observation& obs, Command& cmd) override { cmd.value[0] = obs.t > 0.01 ? NAN : 0.0; }
};

TEST(Simulation, NonFiniteCommandIsASimulationError) {
  auto m = loadModelFromString(railXml(2));
  NanController c;
  Simulation sim(m.get(), nullptr, "p", c, SimulationOptions{});
  sim.reset(Vec::Zero(1), Vec::Zero(1));
  try {
    for (int k = 0; k < 100; ++k) sim.step();
    FAIL() << "expected SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    EXPECT_LT(sim.time(), 0.02);
  }
}

TEST(Simulation, ControllerModelSuppliesTheTerms) {
  auto plant = loadModelFromString(railXml(2));
  auto nominal = loadModelFromString(railXml(5));
  Pd pd(8, 2);
  Simulation sim(plant.get(), nominal.get(), "p", pd, SimulationOptions{});
  sim.reset(Vec::Constant(1, 1.0), Vec::Zero(1));
  sim.step();
  EXPECT_DOUBLE_EQ(pd.last_M, 5.0);
  auto wrong = loadModelFromString("<mujoco><worldbody><body><joint type=\"hinge\"/><geom size=\".1\"/></body>"
                                   "<body><joint type=\"hinge\"/><geom size=\".1\"/></body></worldbody></mujoco>");
  EXPECT_THROW(Simulation(plant.get(), wrong.get(), "p", pd, SimulationOptions{}), ModelError);
}

TEST(Simulation, ParallelRunsMatchSequentialOnes) {
  double sequential_rk4 = 0, sequential_euler = 0;
  runPd(Integrator::kRK4, 1e-3, &sequential_rk4);
  runPd(Integrator::kEuler, 1e-3, &sequential_euler);
  double a = 0, b = 0;
  std::thread t1([&] { runPd(Integrator::kRK4, 1e-3, &a); });
  std::thread t2([&] { runPd(Integrator::kEuler, 1e-3, &b); });
  t1.join();
  t2.join();
  EXPECT_EQ(a, sequential_rk4);
  EXPECT_EQ(b, sequential_euler);
}

TEST(Simulation, TorquesDriveTheModelsMotorsWhenItHasThem) {
  // The same rail with a motor of gear 4: the closed loop must be unchanged.
  std::string xml = railXml(2);
  xml.replace(xml.find("</mujoco>"), 9, "<actuator><motor joint=\"x\" gear=\"4\"/></actuator></mujoco>");
  auto with_motor = loadModelFromString(xml);
  auto plain = loadModelFromString(railXml(2));
  Pd a(8, 2), b(8, 2);
  Simulation sa(with_motor.get(), nullptr, "p", a, SimulationOptions{});
  Simulation sb(plain.get(), nullptr, "p", b, SimulationOptions{});
  sa.reset(Vec::Constant(1, 1.0), Vec::Zero(1));
  sb.reset(Vec::Constant(1, 1.0), Vec::Zero(1));
  for (int k = 0; k < 500; ++k) {
    sa.step();
    sb.step();
  }
  EXPECT_NEAR(sa.data()->qpos[0], sb.data()->qpos[0], 1e-12);
  EXPECT_NE(sa.data()->ctrl[0], 0.0);
  EXPECT_EQ(sa.data()->qfrc_applied[0], 0.0);
  EXPECT_NEAR(sa.data()->actuator_force[0] * 4, -8 * sa.data()->qpos[0] - 2 * sa.data()->qvel[0], 0.05);
}

TEST(Simulation, RejectsWrongInitialStateSize) {
  auto m = loadModelFromString(railXml(2));
  Pd pd(1, 1);
  Simulation sim(m.get(), nullptr, "p", pd, SimulationOptions{});
  EXPECT_THROW(sim.reset(Vec::Zero(2), Vec::Zero(1)), std::invalid_argument);
}

}  // namespace
}  // namespace robosim::sim
