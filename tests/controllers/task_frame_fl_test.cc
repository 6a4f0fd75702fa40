#include "controllers/task_frame_fl.h"

#include <random>

#include <gtest/gtest.h>

#include "controllers/registry.h"
#include "scenarios/reference/rp_planar.h"
#include "sim/model_loader.h"
#include "sim/simulation.h"
#include "tests/support/alloc_counter.h"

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
  auto law = std::make_shared<sim::BangCoastBang>(5, 3, 2);
  p.reference = std::make_shared<sim::LinearPath>(Vector2d(2, 3), Vector2d(-2, 0), law);
  return p;
}

TEST(TaskFrameFL, ValidatesParametersWithSizes) {
  auto p = rpParams();
  p.kd = Eigen::Vector3d(1, 2, 3);
  try {
    TaskFrameFL c(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("|kp| = 2, |kd| = 3"), std::string::npos) << e.what();
  }
  p = rpParams();
  p.R(0, 0) = 2;
  EXPECT_THROW(TaskFrameFL{p}, std::invalid_argument);
  p = rpParams();
  p.task_axes = {0, 0};
  EXPECT_THROW(TaskFrameFL{p}, std::invalid_argument);
  p = rpParams();
  p.reference.reset();
  EXPECT_THROW(TaskFrameFL{p}, std::invalid_argument);
}

TEST(TaskFrameFL, NeedsASquareTaskJacobian) {
  auto m = sim::loadModelFromString(R"(<mujoco><worldbody><body><joint type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size=".05"/><body pos="1 0 0"><joint type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size=".05"/><body pos="1 0 0"><joint type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size=".05"/><site name="ee" pos="1 0 0"/></body></body></body>
    </worldbody></mujoco>)");
  sim::ModelTerms terms(m.get(), "ee");
  Observation obs;
  obs.q = obs.qd = Eigen::VectorXd::Zero(3);
  obs.terms = &terms;
  TaskFrameFL c(rpParams());
  try {
    c.reset(obs);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("square"), std::string::npos) << e.what();
  }
}

TEST(TaskFrameFL, CommandEqualsTheClosedFormLawAtRandomStates) {
  auto m = sim::loadModel("models/rp_planar.xml");
  sim::ModelTerms terms(m.get(), "ee");
  const auto params = rpParams();
  TaskFrameFL c(params);
  Observation obs;
  obs.q = obs.qd = Eigen::VectorXd::Zero(2);
  obs.terms = &terms;
  terms.evaluate(Eigen::Vector2d(0, 2), Eigen::Vector2d::Zero());
  c.reset(obs);
  Command cmd;
  cmd.value.setZero(2);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-2, 2);
  Eigen::VectorXd pd(2), vd(2), ad(2);
  for (int k = 0; k < 100; ++k) {
    obs.t = 1 + 0.5 * u(rng);
    obs.q = Vector2d(u(rng), 1.5 + std::abs(u(rng)));
    obs.qd = Vector2d(u(rng), u(rng));
    terms.evaluate(obs.q, obs.qd);
    c.compute(obs, cmd);
    params.reference->evaluate(obs.t, pd, vd, ad);
    const Vector2d expected =
        rp::taskFrameFLCommand({10, 2.5, 20, 20}, obs.q, obs.qd, params.R, params.kp, params.kd, pd, vd, ad);
    EXPECT_LT((cmd.value - expected).norm(), 1e-9 * (1 + expected.norm()));
    EXPECT_EQ(cmd.failure, nullptr);
  }
}

TEST(TaskFrameFL, ReportsASingularJacobianInsteadOfDividing) {
  auto m = sim::loadModel("models/rp_planar.xml");
  sim::ModelTerms terms(m.get(), "ee");
  TaskFrameFL c(rpParams());
  Observation obs;
  obs.q = Vector2d(0.3, 0.0);  // end effector on axis 1
  obs.qd = Vector2d::Zero();
  obs.terms = &terms;
  terms.evaluate(obs.q, obs.qd);
  c.reset(obs);
  Command cmd;
  cmd.value.setZero(2);
  c.compute(obs, cmd);
  ASSERT_NE(cmd.failure, nullptr);
  EXPECT_TRUE(cmd.value.isZero());
}

TEST(TaskFrameFL, ComputeAndTheClosedLoopStepDoNotAllocate) {
  auto m = sim::loadModel("models/rp_planar.xml");
  TaskFrameFL c(rpParams());
  for (auto integrator : {sim::Integrator::kRK4, sim::Integrator::kEuler}) {
    sim::SimulationOptions o;
    o.integrator = integrator;
    sim::Simulation s(m.get(), nullptr, "ee", c, o);
    s.reset(Vector2d(0, 2), Vector2d::Zero());
    s.step();  // warm-up
    test::AllocationCounter counter;
    for (int k = 0; k < 500; ++k) s.step();  // crosses the breakpoint-free ramp
    EXPECT_EQ(counter.count(), 0);
  }
  // compute() alone, with a separate controller model (terms evaluated on its own data).
  auto nominal = sim::loadModel("models/rp_planar.xml");
  sim::SimulationOptions o;
  sim::Simulation s(m.get(), nominal.get(), "ee", c, o);
  s.reset(Vector2d(0, 2), Vector2d::Zero());
  s.step();
  test::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) s.step();
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace robosim::controllers
