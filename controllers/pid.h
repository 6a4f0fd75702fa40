// Joint-space PID with the integral as continuous controller state (seed 000 ex. 3, eq. (11)):
//   u_j = KP_j e_j + KD_j ė_j + KI_j z_j,   ż_j = e_j,   e = q_d(t) - q,
// on the listed joints (the others get no command). With a constant set point ė = -q̇, the
// seed's form. z is integrated by the simulation's own scheme, so RK4 stays fourth order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/joint_set.h"
#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

struct PidParams {
  std::vector<std::string> joints;  // one-dof joints, actuated
  Eigen::VectorXd kp;  // (n) [N/m | N m/rad]
  Eigen::VectorXd kd;  // (n) [N s/m | N m s/rad]
  Eigen::VectorXd ki;  // (n) [N/(m s) | N m/(rad s)]
  std::shared_ptr<const core::Reference> reference;  // q_d(t), dim n
};

class Pid final : public core::Controller {
 public:
  // Throws core::ConfigError naming inconsistent sizes or non-finite gains.
  explicit Pid(PidParams params);
  std::string name() const override { return "pid"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  void configure(const core::ModelTerms& model) override;
  // z_<joint> [m s | rad s]
  std::vector<core::SignalSpec> state() const override;
  // e_<joint>, u_i_<joint> (the integral action KI z)
  std::vector<core::SignalSpec> signals() const override;
  std::vector<double> breakpoints() const override { return p_.reference->breakpoints(); }
  void compute(const core::Observation& obs, const Eigen::VectorXd& z, core::ControllerOutput& out) override;

 private:
  PidParams p_;
  JointSet joints_;
  Eigen::VectorXd qd_, qdd_, qdd2_;  // reference outputs (n)
};

}  // namespace robosim::controllers
