#include "controllers/task_frame_fl.h"

#include <random>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/trajectory.h"
#include "scenarios/reference/rp_planar.h"
#include "sim/model_loader.h"

namespace robosim::controllers {
namespace {

namespace rp = reference::rp_planar;
using Eigen::Vector2d;

TaskFrameFLParams rpParams() {
  TaskFrameFLParams p;
  p.task_axes = {0, 1};
  p.R = rp::pathFrame(Vector2d(2, 3), Vector2d(-2, 0));
  p.kp = Vector2d(4, 16);
  p.kd = Vector2d(4, 8);
  auto law = std::make_shared<core::BangCoastBang>(5, 3, 2);
  p.reference = std::make_shared<core::LinearPath>(Vector2d(2, 3), Vector2d(-2, 0), law);
  return p;
}

TEST(TaskFrameFL, ValidatesParametersWithSizes) {
  auto p = rpParams();
  p.kd = Eigen::Vector3d(1, 2, 3);
  try {
    TaskFrameFL c(p);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("|kp| = 2, |kd| = 3"), std::string::npos) << e.what();
  }
  p = rpParams();
  p.R(0, 0) = 2;
  EXPECT_THROW(TaskFrameFL{p}, core::ConfigError);
  p = rpParams();
  p.task_axes = {0, 0};
  EXPECT_THROW(TaskFrameFL{p}, core::ConfigError);
  p = rpParams();
  p.reference.reset();
  EXPECT_THROW(TaskFrameFL{p}, core::ConfigError);
  p = rpParams();
  p.axis_names = {"t"};
  EXPECT_THROW(TaskFrameFL{p}, core::ConfigError);
}

TEST(TaskFrameFL, NeedsASquareTaskJacobian) {
  auto m = sim::loadModelFromString(R"(<mujoco><worldbody><body><joint type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size=".05"/><body pos="1 0 0"><joint type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size=".05"/><body pos="1 0 0"><joint type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size=".05"/><site name="ee" pos="1 0 0"/></body></body></body>
    </worldbody></mujoco>)");
  core::ModelTerms terms(m.get(), {"ee"});
  TaskFrameFL c(rpParams());
  try {
    c.configure(terms);
    FAIL();
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("square"), std::string::npos) << e.what();
  }
}

struct Harness {
  sim::ModelPtr m = sim::loadModel("models/rp_planar.xml");
  core::ModelTerms terms{m.get(), {"ee"}};
  core::Observation obs;
  core::ControllerOutput out;
  explicit Harness(core::Controller& c) {
    obs.q = obs.qd = Eigen::VectorXd::Zero(2);
    obs.model = &terms;
    c.configure(terms);
    out.command.value.setZero(2);
    out.signals.setZero(static_cast<Eigen::Index>(c.signals().size()));
  }
  void at(double t, const Vector2d& q, const Vector2d& qd) {
    obs.t = t;
    obs.q = q;
    obs.qd = qd;
    terms.evaluate(q.data(), qd.data());
  }
};

TEST(TaskFrameFL, CommandEqualsTheClosedFormLawAtRandomStates) {
  const auto params = rpParams();
  TaskFrameFL c(params);
  Harness h(c);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-2, 2);
  Eigen::VectorXd pd(2), vd(2), ad(2);
  for (int k = 0; k < 100; ++k) {
    h.at(1 + 0.5 * u(rng), Vector2d(u(rng), 1.5 + std::abs(u(rng))), Vector2d(u(rng), u(rng)));
    c.compute(h.obs, Eigen::VectorXd(), h.out);
    params.reference->evaluate(h.obs.t, pd, vd, ad);
    const Vector2d expected = rp::taskFrameFLCommand({10, 2.5, 20, 20}, h.obs.q, h.obs.qd, params.R, params.kp,
                                                     params.kd, pd, vd, ad);
    EXPECT_LT((h.out.command.value - expected).norm(), 1e-9 * (1 + expected.norm()));
    EXPECT_EQ(h.out.failure, nullptr);
    // Published signals: the task-frame error is R^T (p_d - p) with the closed-form kinematics.
    const Vector2d eR = params.R.transpose() * (pd - rp::position(h.obs.q));
    EXPECT_LT((h.out.signals.tail<2>() - eR).norm(), 1e-12);
  }
  EXPECT_EQ(c.signals()[6].name, "e_1");
}

TEST(TaskFrameFL, ReportsASingularJacobianInsteadOfDividing) {
  TaskFrameFL c(rpParams());
  Harness h(c);
  h.at(0, Vector2d(0.3, 0.0), Vector2d::Zero());  // end effector on axis 1
  c.compute(h.obs, Eigen::VectorXd(), h.out);
  ASSERT_NE(h.out.failure, nullptr);
  EXPECT_TRUE(h.out.command.value.isZero());
}

}  // namespace
}  // namespace robosim::controllers
