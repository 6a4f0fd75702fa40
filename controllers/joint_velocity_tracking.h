// Kinematic joint-space tracking: joint velocities q̇ = q̇_d(t) + K (q_d(t) - q) on the listed
// joints, so that each error obeys ė = -k e (a planned joint trajectory followed exactly from a
// matched start, and any offset removed at rate k).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/joint_set.h"
#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

struct JointVelocityTrackingParams {
  std::vector<std::string> joints;  // one-dof joints, actuated
  Eigen::VectorXd k;                // (n) gains [1/s], >= 0
  std::shared_ptr<const core::Reference> reference;  // q_d(t), dim n
};

class JointVelocityTracking final : public core::Controller {
 public:
  explicit JointVelocityTracking(JointVelocityTrackingParams params);
  std::string name() const override { return "joint_velocity_tracking"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kJointVelocity; }
  void configure(const core::ModelTerms& model) override;
  // <joint>_d (desired position), <joint>_dot_d, <joint>_ddot_d (its derivatives)
  std::vector<core::SignalSpec> signals() const override;
  std::vector<double> breakpoints() const override { return p_.reference->breakpoints(); }
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  JointVelocityTrackingParams p_;
  JointSet joints_;
  Eigen::VectorXd q_d_, v_d_, a_d_;  // reference outputs (n)
};

}  // namespace robosim::controllers
