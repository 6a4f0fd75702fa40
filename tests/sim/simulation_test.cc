// Closed-loop stepping: integrators, control timing, velocity realizations, breakpoints,
// failures, sensors and passive dofs, a separate controller model and parallel runs.
#include "sim/simulation.h"

#include <cmath>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "scenarios/reference/second_order_response.h"

namespace robosim::sim {
namespace {

using core::CommandKind;
using core::ControllerOutput;
using core::Observation;
using Vec = Eigen::VectorXd;

// A block on a frictionless horizontal rail: m q'' = tau.
std::string railXml(double mass_kg, const std::string& extra = "") {
  return "<mujoco><option gravity=\"0 0 -9.81\"/><worldbody><body name=\"block\">"
         "<joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/><geom type=\"box\" size=\"0.1 0.1 0.1\" contype=\"0\" "
         "conaffinity=\"0\"/><inertial pos=\"0 0 0\" mass=\"" +
         std::to_string(mass_kg) + "\" diaginertia=\"1 1 1\"/><site name=\"p\"/></body></worldbody>" + extra +
         "</mujoco>";
}

class Pd final : public core::Controller {
 public:
  Pd(double kp, double kd) : kp_(kp), kd_(kd) { times.reserve(4096); }
  std::string name() const override { return "pd"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  void configure(const core::ModelTerms&) override {}
  void compute(const Observation& obs, const Vec&, ControllerOutput& out) override {
    if (times.size() < times.capacity()) times.push_back(obs.t);
    last_M = obs.model->M()(0, 0);
    out.command.value[0] = -kp_ * obs.q[0] - kd_ * obs.qd[0];
  }
  std::vector<double> times;
  double last_M = 0;

 private:
  double kp_, kd_;
};

struct Rollout {
  double max_err = 0, final_q = 0;
};

Rollout runPd(Integrator integ, double dt) {
  auto m = loadModelFromString(railXml(2));
  Pd pd(8, 2);
  SimulationOptions o;
  o.dt_s = dt;
  o.integrator = integ;
  Simulation sim(m.get(), nullptr, pd, o);
  sim.startTrial(Vec::Constant(1, 1.0), Vec::Constant(1, 0.5));
  const reference::SecondOrderResponse cf(8.0 / 2, 2.0 / 2, 1.0, 0.5);
  Rollout r;
  const long n = std::lround(2.0 / dt);
  for (long k = 0; k < n; ++k) {
    sim.step();
    r.max_err = std::max(r.max_err, std::abs(sim.data()->qpos[0] - cf.value(sim.time())));
  }
  r.final_q = sim.data()->qpos[0];
  return r;
}

TEST(Simulation, ContinuousRk4IntegratesTheTrueClosedLoop) { EXPECT_LT(runPd(Integrator::kRK4, 1e-3).max_err, 1e-11); }

TEST(Simulation, EulerIsFirstOrder) {
  const double e1 = runPd(Integrator::kEuler, 2e-3).max_err, e2 = runPd(Integrator::kEuler, 1e-3).max_err;
  EXPECT_GT(e1, 1e-5);
  EXPECT_NEAR(e1 / e2, 2.0, 0.3);
}

TEST(Simulation, ContinuousRk4EvaluatesEveryStage) {
  auto m = loadModelFromString(railXml(2));
  Pd pd(8, 2);
  Simulation sim(m.get(), nullptr, pd, SimulationOptions{});
  sim.startTrial(Vec::Constant(1, 1.0), Vec::Zero(1));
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
  SimulationOptions o;
  o.timing = ControlTiming::kSampled;
  o.control_period_s = 0.01;
  Simulation sim(m.get(), nullptr, pd, o);
  std::vector<double> commands;
  sim.setHook([&](const Sample& s) { commands.push_back(s.command.value[0]); });
  sim.startTrial(Vec::Constant(1, 1.0), Vec::Zero(1));
  for (int k = 0; k < 100; ++k) sim.step();
  EXPECT_EQ(pd.times.size(), 10u);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(commands[k], commands[k - k % 10]) << "step " << k;
  EXPECT_NE(commands[0], commands[10]);
  o.control_period_s = 0.0025;
  EXPECT_THROW(Simulation(m.get(), nullptr, pd, o), std::invalid_argument) << "not a whole multiple of dt";
}

class ConstantVelocity final : public core::Controller {
 public:
  explicit ConstantVelocity(double v) : v_(v) {}
  std::string name() const override { return "constant_velocity"; }
  CommandKind commandKind() const override { return CommandKind::kJointVelocity; }
  void configure(const core::ModelTerms&) override {}
  void compute(const Observation& obs, const Vec&, ControllerOutput& out) override {
    seen_qd.push_back(obs.qd[0]);
    out.command.value[0] = v_ * (1 + obs.t);
  }
  std::vector<double> seen_qd;

 private:
  double v_;
};

TEST(Simulation, IdealVelocityIsFollowedExactlyAndObservedConsistently) {
  auto m = loadModelFromString(railXml(2));
  ConstantVelocity c(0.3);
  Simulation sim(m.get(), nullptr, c, SimulationOptions{});
  std::vector<double> logged_qd;
  sim.setHook([&](const Sample& s) { logged_qd.push_back(s.data->qvel[0]); });
  sim.startTrial(Vec::Constant(1, 0.1), Vec::Zero(1));
  for (int k = 0; k < 1000; ++k) sim.step();
  // q(t) = 0.1 + 0.3 (t + t^2/2): RK4 is exact for a quadratic.
  EXPECT_NEAR(sim.data()->qpos[0], 0.1 + 0.3 * 1.5, 1e-12);
  // The logged velocity is the command at the row's time; stages see the velocity they were reached with.
  for (size_t k = 0; k < logged_qd.size(); ++k) EXPECT_NEAR(logged_qd[k], 0.3 * (1 + 1e-3 * k), 1e-12);
  // Stage k of a step sees the command of stage k - 1: stages at t0, t0 + h/2, t0 + h/2, t0 + h.
  ASSERT_EQ(c.seen_qd.size(), 4000u);
  for (size_t k = 0; k < 1000; ++k) {
    const double t0 = 1e-3 * k, h = 1e-3;
    EXPECT_NEAR(c.seen_qd[4 * k + 1], 0.3 * (1 + t0), 1e-12);
    EXPECT_NEAR(c.seen_qd[4 * k + 2], 0.3 * (1 + t0 + h / 2), 1e-12);
    EXPECT_NEAR(c.seen_qd[4 * k + 3], 0.3 * (1 + t0 + h / 2), 1e-12);
  }
}

TEST(Simulation, ServoVelocityConvergesThroughTheDynamics) {
  auto m = loadModelFromString(railXml(2));
  class Constant final : public core::Controller {
   public:
    std::string name() const override { return "constant"; }
    CommandKind commandKind() const override { return CommandKind::kJointVelocity; }
    void configure(const core::ModelTerms&) override {}
    void compute(const Observation&, const Vec&, ControllerOutput& out) override { out.command.value[0] = 0.3; }
  } c;
  SimulationOptions o;
  o.velocity = VelocityRealization::kServo;
  Simulation sim(m.get(), nullptr, c, o);
  sim.startTrial(Vec::Constant(1, 0.1), Vec::Zero(1));
  sim.step();
  EXPECT_LT(sim.data()->qvel[0], 0.3 * 0.5) << "a real plant accelerates, it does not jump";
  for (int k = 0; k < 200; ++k) sim.step();
  // First-order servo: qd = v (1 - exp(-Kv t)).
  EXPECT_NEAR(sim.data()->qvel[0], 0.3 * (1 - std::exp(-200 * sim.time())), 1e-6);
}

// tau = m a_ref(t) with a_ref = 1 before t_b, 0 after: q(t) known in closed form.
class StepAcceleration final : public core::Controller {
 public:
  StepAcceleration(double tb, bool declare) : tb_(tb), declare_(declare) {}
  std::string name() const override { return "step_acceleration"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  void configure(const core::ModelTerms&) override {}
  std::vector<double> breakpoints() const override { return declare_ ? std::vector<double>{tb_} : std::vector<double>{}; }
  void compute(const Observation& obs, const Vec&, ControllerOutput& out) override {
    out.command.value[0] = obs.model->M()(0, 0) * (obs.t < tb_ ? 1 : 0);
  }

 private:
  double tb_;
  bool declare_;
};

double stepAccelerationError(bool breakpoints) {
  const double tb = 0.3337777;
  auto m = loadModelFromString(railXml(2));
  StepAcceleration c(tb, breakpoints);
  Simulation sim(m.get(), nullptr, c, SimulationOptions{});
  sim.startTrial(Vec::Zero(1), Vec::Zero(1));
  for (int k = 0; k < 1000; ++k) sim.step();
  const double exact = 0.5 * tb * tb + tb * (1.0 - tb);
  return std::abs(sim.data()->qpos[0] - exact);
}

TEST(Simulation, BreakpointsKeepRk4ExactAcrossAJump) {
  EXPECT_LT(stepAccelerationError(true), 1e-12);
  EXPECT_GT(stepAccelerationError(false), 1e-5) << "without the split RK4 smears the jump";
}

class NanController final : public core::Controller {
 public:
  std::string name() const override { return "nan"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  void configure(const core::ModelTerms&) override {}
  void compute(const Observation& obs, const Vec&, ControllerOutput& out) override {
    out.command.value[0] = obs.t > 0.01 ? NAN : 0.0;
  }
};

TEST(Simulation, NonFiniteCommandIsASimulationError) {
  auto m = loadModelFromString(railXml(2));
  NanController c;
  Simulation sim(m.get(), nullptr, c, SimulationOptions{});
  sim.startTrial(Vec::Zero(1), Vec::Zero(1));
  try {
    for (int k = 0; k < 100; ++k) sim.step();
    FAIL() << "expected SimulationError";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    EXPECT_LT(sim.time(), 0.02);
  }
}

TEST(Simulation, DivergenceKeepsTheLastFiniteSample) {
  // Absurd gains with Euler: the state blows up within a few steps; no MuJoCo reset rewrites time.
  auto m = loadModelFromString(railXml(2));
  Pd pd(1e12, 0);
  SimulationOptions o;
  o.integrator = Integrator::kEuler;
  Simulation sim(m.get(), nullptr, pd, o);
  std::vector<double> t, q;
  sim.setHook([&](const Sample& s) {
    t.push_back(s.t);
    q.push_back(s.data->qpos[0]);
  });
  sim.startTrial(Vec::Constant(1, 1.0), Vec::Zero(1));
  EXPECT_THROW(
      for (int k = 0; k < 1000; ++k) sim.step(), SimulationError);
  ASSERT_GE(t.size(), 2u);
  for (size_t k = 1; k < t.size(); ++k) EXPECT_GT(t[k], t[k - 1]) << "time only moves forward";
  EXPECT_TRUE(std::isfinite(q.back()));
}

TEST(Simulation, ControllerModelSuppliesTheTerms) {
  auto plant = loadModelFromString(railXml(2));
  auto nominal = loadModelFromString(railXml(5));
  Pd pd(8, 2);
  Simulation sim(plant.get(), nominal.get(), pd, SimulationOptions{});
  sim.startTrial(Vec::Constant(1, 1.0), Vec::Zero(1));
  sim.step();
  EXPECT_DOUBLE_EQ(pd.last_M, 5.0);
  auto wrong = loadModelFromString("<mujoco><worldbody><body><joint type=\"hinge\"/><geom size=\".1\"/></body>"
                                   "<body><joint type=\"hinge\"/><geom size=\".1\"/></body></worldbody></mujoco>");
  EXPECT_THROW(Simulation(plant.get(), wrong.get(), pd, SimulationOptions{}), ModelError);
}

TEST(Simulation, ParallelRunsMatchSequentialOnes) {
  const double sequential_rk4 = runPd(Integrator::kRK4, 1e-3).final_q;
  const double sequential_euler = runPd(Integrator::kEuler, 1e-3).final_q;
  double a = 0, b = 0;
  std::thread t1([&] { a = runPd(Integrator::kRK4, 1e-3).final_q; });
  std::thread t2([&] { b = runPd(Integrator::kEuler, 1e-3).final_q; });
  t1.join();
  t2.join();
  EXPECT_EQ(a, sequential_rk4);
  EXPECT_EQ(b, sequential_euler);
}

TEST(Simulation, TorquesDriveTheModelsMotorsWhenItHasThem) {
  // The same rail with a motor of gear 4: the closed loop must be unchanged.
  auto with_motor = loadModelFromString(railXml(2, "<actuator><motor joint=\"x\" gear=\"4\"/></actuator>"));
  auto plain = loadModelFromString(railXml(2));
  Pd a(8, 2), b(8, 2);
  Simulation sa(with_motor.get(), nullptr, a, SimulationOptions{});
  Simulation sb(plain.get(), nullptr, b, SimulationOptions{});
  sa.startTrial(Vec::Constant(1, 1.0), Vec::Zero(1));
  sb.startTrial(Vec::Constant(1, 1.0), Vec::Zero(1));
  for (int k = 0; k < 500; ++k) {
    sa.step();
    sb.step();
  }
  EXPECT_NEAR(sa.data()->qpos[0], sb.data()->qpos[0], 1e-12);
  EXPECT_NE(sa.data()->ctrl[0], 0.0);
  EXPECT_EQ(sa.data()->qfrc_applied[0], 0.0);
}

TEST(Simulation, RejectsWrongInitialStateAndStepsOutsideATrial) {
  auto m = loadModelFromString(railXml(2));
  Pd pd(1, 1);
  Simulation sim(m.get(), nullptr, pd, SimulationOptions{});
  EXPECT_THROW(sim.startTrial(Vec::Zero(2), Vec::Zero(1)), std::invalid_argument);
  EXPECT_THROW(sim.step(), std::logic_error);
}

// Two blocks on two rails; only the first is actuated (as the load of an elastic cable).
const char* kTwoRails = R"(
<mujoco><worldbody>
  <body name="a"><joint name="a" type="slide" axis="1 0 0"/><geom type="box" size=".1 .1 .1" contype="0" conaffinity="0"/></body>
  <body name="b" pos="0 1 0"><joint name="b" type="slide" axis="1 0 0"/><geom type="box" size=".1 .1 .1" contype="0" conaffinity="0"/></body>
</worldbody>
<sensor><jointpos joint="a" name="a_pos"/><jointvel joint="b" name="b_vel"/></sensor>
</mujoco>)";

class PushBoth final : public core::Controller {
 public:
  explicit PushBoth(double on_b) : on_b_(on_b) {}
  std::string name() const override { return "push_both"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  core::ObservationRequest request() const override { return {{}, {"a_pos", "b_vel"}, false}; }
  void configure(const core::ModelTerms& m) override { actuated = m.actuated(); }
  void compute(const Observation& obs, const Vec&, ControllerOutput& out) override {
    // The sensors are read at the stage being evaluated.
    sensor_mismatch = std::max({sensor_mismatch, std::abs(obs.sensors[0][0] - obs.q[0]),
                                std::abs(obs.sensors[1][0] - obs.qd[1])});
    out.command.value[0] = 1 + obs.t;
    out.command.value[1] = on_b_;
  }
  std::vector<bool> actuated;
  double sensor_mismatch = 0;

 private:
  double on_b_;
};

TEST(Simulation, SensorsAreReadAtEveryStage) {
  auto m = loadModelFromString(kTwoRails);
  PushBoth c(0);
  SimulationOptions o;
  o.actuated_joints = {"a"};
  Simulation sim(m.get(), nullptr, c, o);
  sim.startTrial(Vec::Zero(2), Vec::Constant(2, 0.5));
  for (int k = 0; k < 100; ++k) sim.step();
  EXPECT_EQ(c.actuated, (std::vector<bool>{true, false}));
  EXPECT_EQ(c.sensor_mismatch, 0.0);
  EXPECT_NEAR(sim.data()->qvel[1], 0.5, 1e-15) << "the passive block coasts";
}

TEST(Simulation, ACommandOnAPassiveDofIsAConfigurationError) {
  auto m = loadModelFromString(kTwoRails);
  PushBoth c(2.0);
  SimulationOptions o;
  o.actuated_joints = {"a"};
  Simulation sim(m.get(), nullptr, c, o);
  sim.startTrial(Vec::Zero(2), Vec::Zero(2));
  try {
    sim.step();
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("passive dof 'b'"), std::string::npos) << e.what();
  }
  o.actuated_joints = {"nope"};
  EXPECT_THROW(Simulation(m.get(), nullptr, c, o), core::ModelError);
}

TEST(Simulation, MotorsDefineTheActuatedDofs) {
  auto m = loadModelFromString(std::string(kTwoRails).replace(std::string(kTwoRails).find("<sensor>"), 0,
                                                              "<actuator><motor joint=\"b\"/></actuator>"));
  PushBoth c(0);
  Simulation sim(m.get(), nullptr, c, SimulationOptions{});
  EXPECT_EQ(sim.actuated(), (std::vector<bool>{false, true}));
}

TEST(Simulation, ContinuousStateIsIntegratedWithThePlant) {
  // x' = t: x(t) = t^2 / 2, exact for RK4; a held derivative under sampled control advances by rectangles.
  class Clock final : public core::Controller {
   public:
    std::string name() const override { return "clock"; }
    CommandKind commandKind() const override { return CommandKind::kTorque; }
    void configure(const core::ModelTerms&) override {}
    std::vector<core::SignalSpec> state() const override { return {{"x", "s^2", "integral of t"}}; }
    void reset(const Observation&, Eigen::Ref<Vec> x0) override { x0[0] = 0.25; }
    void compute(const Observation& obs, const Vec&, ControllerOutput& out) override {
      out.command.value[0] = 0;
      out.state_dot[0] = obs.t;
    }
  } c;
  auto m = loadModelFromString(railXml(2));
  for (auto timing : {ControlTiming::kContinuous, ControlTiming::kSampled}) {
    SimulationOptions o;
    o.timing = timing;
    o.control_period_s = 0.01;
    Simulation sim(m.get(), nullptr, c, o);
    sim.startTrial(Vec::Zero(1), Vec::Zero(1));
    for (int k = 0; k < 1000; ++k) sim.step();
    if (timing == ControlTiming::kContinuous) {
      EXPECT_NEAR(sim.controllerState()[0], 0.25 + 0.5, 1e-13);
    } else {
      EXPECT_NEAR(sim.controllerState()[0], 0.25 + 0.01 * 0.01 * (99 * 100 / 2.0), 1e-12);  // sum of k T_s * T_s
    }
  }
}

// The bound model is frozen: a simulation steps a copy of its own, so that the model's bytes are the
// same after a run (at another dt, through a breakpoint's sub-interval) and one const model serves
// simulations on two threads at once, each as it does alone.
std::vector<char> modelBytes(const mjModel* m) {
  std::vector<char> bytes(static_cast<size_t>(mj_sizeModel(m)));
  mj_saveModel(m, nullptr, bytes.data(), static_cast<int>(bytes.size()));
  return bytes;
}

double runOnFrozen(const mjModel* m, double dt) {
  Pd pd(8, 2);
  SimulationOptions o;
  o.dt_s = dt;
  o.integrator = Integrator::kEuler;  // mj_Euler reads the step from the model
  Simulation sim(m, nullptr, pd, o);
  sim.startTrial(Vec::Constant(1, 1.0), Vec::Constant(1, 0.5));
  for (int i = 0; i < 2000; ++i) sim.step();
  sim.endTrial();
  return sim.data()->qpos[0];
}

TEST(FrozenModel, ARunWritesNothingIntoTheBoundModel) {
  const core::ModelPtr m = loadModelFromString(railXml(2));
  const std::vector<char> before = modelBytes(m.get());
  const double timestep_before = m->opt.timestep;
  const mjModel* frozen = m.get();
  const double q = runOnFrozen(frozen, 0.0025);  // not the file's 0.002
  EXPECT_TRUE(std::isfinite(q));
  EXPECT_EQ(m->opt.timestep, timestep_before);
  EXPECT_EQ(modelBytes(m.get()), before) << "the bound model changed during the run";
}

TEST(FrozenModel, OneConstModelServesTwoThreadsAsEachAlone) {
  const core::ModelPtr m = loadModelFromString(railXml(2));
  const double alone_a = runOnFrozen(m.get(), 1e-3), alone_b = runOnFrozen(m.get(), 3e-3);
  double a = 0, b = 0;
  std::thread t1([&] { a = runOnFrozen(m.get(), 1e-3); });
  std::thread t2([&] { b = runOnFrozen(m.get(), 3e-3); });
  t1.join();
  t2.join();
  EXPECT_EQ(a, alone_a);
  EXPECT_EQ(b, alone_b);
  EXPECT_NE(alone_a, alone_b) << "the two steps give two results";
}

}  // namespace
}  // namespace robosim::sim
