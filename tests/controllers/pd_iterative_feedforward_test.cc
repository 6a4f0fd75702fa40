#include "controllers/pd_iterative_feedforward.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/joint_references.h"
#include "sim/model_loader.h"
#include "sim/simulation.h"

namespace robosim::controllers {
namespace {

using Vec = Eigen::VectorXd;

PdIterativeFeedforwardParams ilcParams() {
  PdIterativeFeedforwardParams p;
  p.joints = {"theta"};
  p.kp = Vec::Constant(1, 50);
  p.kd = Vec::Constant(1, 20);
  p.reference = std::make_shared<core::ConstantReference>(Vec::Constant(1, 0.5));
  return p;
}

// The feedforward is declared memory, not the controller's own: compute() reads it from the
// observation, updateMemory() changes it at a trial's end, and nothing else does.
TEST(PdIterativeFeedforward, ReadsAndUpdatesOnlyItsDeclaredMemory) {
  auto m = sim::loadModel("models/mass_pulley_elastic.xml");
  core::ModelTerms terms(m.get(), {});
  terms.setActuated({true, false});
  PdIterativeFeedforwardParams p = ilcParams();
  p.v0 = Vec::Constant(1, 1.5);
  PdIterativeFeedforward c(p);
  c.configure(terms);
  ASSERT_EQ(c.memory().size(), 1u);
  EXPECT_EQ(c.memory()[0].name, "v_theta");
  EXPECT_EQ(c.memory()[0].unit, "N");
  ASSERT_EQ(c.signals().size(), 1u) << "the feedforward is memory, not a signal";
  Vec v(1);
  c.initialMemory(v);
  EXPECT_EQ(v[0], 1.5) << "v0 before the first trial";
  core::Observation obs;
  obs.q = Eigen::Vector2d(0.7, 0.75);
  obs.qd = Eigen::Vector2d(0.1, 0);
  obs.model = &terms;
  obs.memory = &v;
  core::ControllerOutput out;
  out.command.value.setZero(2);
  out.signals.setZero(1);
  Vec x0(0);
  c.reset(obs, x0);
  c.compute(obs, Vec(), out);
  EXPECT_DOUBLE_EQ(out.command.value[0], 50 * -0.2 - 20 * 0.1 + 1.5);
  EXPECT_EQ(out.command.value[1], 0.0);
  c.endTrial(obs, Vec());
  EXPECT_EQ(v[0], 1.5) << "endTrial() leaves the memory to updateMemory()";
  c.updateMemory(obs, Vec(), v);
  EXPECT_DOUBLE_EQ(v[0], 1.5 + 50 * (0.5 - 0.7)) << "v_1 = v_0 + KL (theta_d - theta_1)";
  c.reset(obs, x0);
  c.compute(obs, Vec(), out);
  EXPECT_DOUBLE_EQ(out.command.value[0], 50 * -0.2 - 20 * 0.1 + v[0]);
  p.learning_gain = Vec::Constant(2, 1);
  EXPECT_THROW(PdIterativeFeedforward{p}, core::ConfigError);
}

// Restorable: a trial run again from the memory the simulation held before it is the same trial, bit
// for bit, with a fresh controller (it keeps nothing of the earlier trials).
TEST(PdIterativeFeedforward, ATrialRunAgainFromItsMemoryIsTheSameTrial) {
  auto m = sim::loadModel("models/mass_pulley_rigid.xml");
  sim::SimulationOptions o;
  o.actuated_joints = {"theta"};
  const Vec q0 = Vec::Zero(2), qd0 = Vec::Zero(2);
  const auto trial = [&](sim::Simulation& s) {
    s.startTrial(q0, qd0);
    for (int i = 0; i < 1500; ++i) s.step();
    s.endTrial();
    return s.data()->qpos[0];
  };
  PdIterativeFeedforward first(ilcParams());
  sim::Simulation a(m.get(), nullptr, first, o);
  trial(a);
  trial(a);
  const Vec before_third = a.memory();
  const double third = trial(a);
  const Vec after_third = a.memory();
  EXPECT_NE(before_third[0], 0.0) << "two trials have taught it something";

  PdIterativeFeedforward fresh(ilcParams());
  sim::Simulation b(m.get(), nullptr, fresh, o);
  EXPECT_EQ(b.memory()[0], 0.0);
  b.setMemory(before_third);
  EXPECT_EQ(trial(b), third);
  EXPECT_EQ(b.memory(), after_third);
  EXPECT_THROW(b.setMemory(Vec::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace robosim::controllers
