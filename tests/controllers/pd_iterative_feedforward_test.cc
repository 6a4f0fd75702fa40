#include "controllers/pd_iterative_feedforward.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/joint_references.h"
#include "sim/model_loader.h"

namespace robosim::controllers {
namespace {

using Vec = Eigen::VectorXd;

TEST(PdIterativeFeedforward, UpdatesItsMemoryOnlyAtTheEndOfATrial) {
  auto m = sim::loadModel("models/mass_pulley_elastic.xml");
  core::ModelTerms terms(m.get(), {});
  terms.setActuated({true, false});
  PdIterativeFeedforwardParams p;
  p.joints = {"theta"};
  p.kp = Vec::Constant(1, 50);
  p.kd = Vec::Constant(1, 20);
  p.reference = std::make_shared<core::ConstantReference>(Vec::Constant(1, 0.5));
  PdIterativeFeedforward c(p);
  c.configure(terms);
  core::Observation obs;
  obs.q = Eigen::Vector2d(0.7, 0.75);
  obs.qd = Eigen::Vector2d(0.1, 0);
  obs.model = &terms;
  core::ControllerOutput out;
  out.command.value.setZero(2);
  out.signals.setZero(2);
  Vec x0(0);
  c.reset(obs, x0);
  c.compute(obs, Vec(), out);
  EXPECT_DOUBLE_EQ(out.command.value[0], 50 * -0.2 - 20 * 0.1 + 0.0);
  EXPECT_EQ(out.command.value[1], 0.0);
  c.endTrial(obs, Vec());
  EXPECT_DOUBLE_EQ(c.feedforward()[0], 50 * (0.5 - 0.7)) << "v_1 = v_0 + KP (theta_d - theta_1)";
  c.reset(obs, x0);
  EXPECT_DOUBLE_EQ(c.feedforward()[0], -10.0) << "reset() keeps the learned feedforward";
  c.compute(obs, Vec(), out);
  EXPECT_DOUBLE_EQ(out.signals[1], -10.0);
  p.learning_gain = Vec::Constant(2, 1);
  EXPECT_THROW(PdIterativeFeedforward{p}, core::ConfigError);
}

}  // namespace
}  // namespace robosim::controllers
