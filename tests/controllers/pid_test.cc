#include "controllers/pid.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/joint_references.h"
#include "sim/model_loader.h"

namespace robosim::controllers {
namespace {

using Vec = Eigen::VectorXd;

PidParams params() {
  PidParams p;
  p.joints = {"theta"};
  p.kp = Vec::Constant(1, 60);
  p.kd = Vec::Constant(1, 20);
  p.ki = Vec::Constant(1, 30);
  p.reference = std::make_shared<core::ConstantReference>(Vec::Constant(1, 0.5));
  return p;
}

TEST(Pid, ValidatesSizesWithExpectedAndGot) {
  auto p = params();
  p.kd = Vec::Constant(2, 1);
  try {
    Pid c(p);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("|kd| = 2, expected 1"), std::string::npos) << e.what();
  }
  p = params();
  p.reference = std::make_shared<core::ConstantReference>(Vec::Zero(2));
  EXPECT_THROW(Pid{p}, core::ConfigError);
  p = params();
  p.ki[0] = NAN;
  EXPECT_THROW(Pid{p}, core::ConfigError);
}

TEST(Pid, LawStateDerivativeAndSignals) {
  auto m = sim::loadModel("models/mass_pulley_rigid.xml");
  core::ModelTerms terms(m.get(), {});
  terms.setActuated({true, false});
  Pid c(params());
  c.configure(terms);
  ASSERT_EQ(c.state().size(), 1u);
  EXPECT_EQ(c.state()[0].name, "z_theta");
  EXPECT_EQ(c.state()[0].unit, "m s");
  core::Observation obs;
  obs.q = Eigen::Vector2d(0.2, 0.2);
  obs.qd = Eigen::Vector2d(0.3, 0.3);
  obs.model = &terms;
  core::ControllerOutput out;
  out.command.value.setZero(2);
  out.state_dot.setZero(1);
  out.signals.setZero(2);
  c.compute(obs, Vec::Constant(1, -0.1), out);
  EXPECT_DOUBLE_EQ(out.command.value[0], 60 * 0.3 - 20 * 0.3 + 30 * -0.1);
  EXPECT_EQ(out.command.value[1], 0) << "no command on the passive dof";
  EXPECT_DOUBLE_EQ(out.state_dot[0], 0.3);
  EXPECT_DOUBLE_EQ(out.signals[1], -3.0);  // integral action
}

TEST(Pid, RefusesPassiveOrUnknownJoints) {
  auto m = sim::loadModel("models/mass_pulley_rigid.xml");
  core::ModelTerms terms(m.get(), {});
  terms.setActuated({true, false});
  auto p = params();
  p.joints = {"drop"};
  Pid passive(p);
  EXPECT_THROW(passive.configure(terms), core::ConfigError);
  p.joints = {"nope"};
  Pid unknown(p);
  EXPECT_THROW(unknown.configure(terms), core::ConfigError);
}

}  // namespace
}  // namespace robosim::controllers
