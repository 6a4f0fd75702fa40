// The controller example of docs/user/own-controller.md ("The controller contract"), verbatim between the markers, run
// on a damped rail: it must configure, integrate its state and converge like any other.
#include <gtest/gtest.h>

#include "sim/model_loader.h"
#include "sim/simulation.h"

namespace {
// --- README example begins ---
#include "core/controller.h"
#include "core/errors.h"

// A PI on one joint, u = kp (q_d - q) + ki z, with z' = q_d - q integrated by the simulation.
struct JointPiParams {
  std::string joint;
  double kp = 0, ki = 0, q_d = 0;  // [N/m], [N/(m s)], [m] for a slide joint
};

class JointPi final : public robosim::core::Controller {
 public:
  explicit JointPi(JointPiParams p) : p_(std::move(p)) {  // validate the parameters here
    if (!(p_.kp > 0) || !(p_.ki >= 0)) throw robosim::core::ConfigError("joint_pi: need kp > 0 and ki >= 0");
  }
  std::string name() const override { return "joint_pi"; }
  robosim::core::CommandKind commandKind() const override { return robosim::core::CommandKind::kTorque; }
  void configure(const robosim::core::ModelTerms& model) override {  // once: check the model, allocate
    dof_ = model.dofOfJoint(p_.joint);                                // ConfigError listing the joints
    qpos_ = model.model()->jnt_qposadr[model.model()->dof_jntid[dof_]];
    if (!model.actuated()[dof_]) throw robosim::core::ConfigError("joint_pi: joint '" + p_.joint + "' is passive");
  }
  std::vector<robosim::core::SignalSpec> state() const override { return {{"z", "m s", "integral of the error"}}; }
  std::vector<robosim::core::SignalSpec> signals() const override { return {{"e", "m", "q_d - q"}}; }
  void compute(const robosim::core::Observation& obs, const Eigen::VectorXd& z,
               robosim::core::ControllerOutput& out) override {  // allocate nothing here
    const double e = p_.q_d - obs.q[qpos_];
    out.command.value.setZero();  // (nv), only actuated dofs may be non-zero
    out.command.value[dof_] = p_.kp * e + p_.ki * z[0];
    out.state_dot[0] = e;  // z', integrated with the plant by the same Euler or RK4
    out.signals[0] = e;    // logged as the column "e"
  }

 private:
  JointPiParams p_;
  int dof_ = 0, qpos_ = 0;
};
// --- README example ends ---

TEST(ReadmeExample, JointPiIntegratesItsStateAndConverges) {
  auto m = robosim::sim::loadModelFromString(
      "<mujoco><worldbody><body><joint name=\"x\" type=\"slide\" axis=\"1 0 0\" damping=\"8\"/>"
      "<geom type=\"box\" size=\".1 .1 .1\" mass=\"1\" contype=\"0\" conaffinity=\"0\"/></body></worldbody></mujoco>");
  JointPi c({"x", 20, 10, 0.5});
  robosim::sim::Simulation sim(m.get(), nullptr, c, robosim::sim::SimulationOptions{});
  sim.startTrial(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  for (int k = 0; k < 20000; ++k) sim.step();
  sim.endTrial();
  EXPECT_NEAR(sim.data()->qpos[0], 0.5, 1e-6);
  EXPECT_GT(sim.controllerState()[0], 0.0);
  EXPECT_THROW(JointPi({"x", -1, 0, 0}), robosim::core::ConfigError);
  JointPi wrong({"nope", 1, 1, 0});
  EXPECT_THROW(robosim::sim::Simulation(m.get(), nullptr, wrong, robosim::sim::SimulationOptions{}),
               robosim::core::ConfigError);
}

}  // namespace
