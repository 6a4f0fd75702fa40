// Computed-torque (inverse-dynamics) tracking of a joint or a task-space point reference, for
// robots with passive dofs tied to actuated ones by joint equality constraints (the rigid cable of
// the mass-pulley) as well as fully actuated ones. At every evaluation it picks the joint
// acceleration q̈ that puts the reference rows on the PD-corrected desired acceleration,
//   D q̈ = r,   r = ÿ_d + KD (ẏ_d - ẏ) + KP (y_d - y) - J̇ q̇  (D = J, y = p: a point; D = S, y = q: joints),
// keeps the controller model's joint equalities (E q̈ = -Ė q̇), and the actuated torques u that
// produce it through the controller model's dynamics, M q̈ + c + g - passive = S_a^T u + E^T λ:
// one square linear system in (q̈, u, λ), solved by LU. With an exact model every reference
// coordinate then obeys ë + KD ė + KP e = 0, decoupled, in the world axes (a point) or per joint.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/joint_set.h"
#include "core/controller.h"
#include "core/reference.h"
#include "core/task.h"

namespace robosim::controllers {

struct ComputedTorqueParams {
  // A joint reference (joints + joint_reference) or a point (point); exactly one.
  std::vector<std::string> joints;                         // one-dof joints of the controller model
  std::shared_ptr<const core::Reference> joint_reference;  // q_d(t), dim joints.size()
  std::optional<core::PointTask> point;                    // frame, axes 0-2 and p_d(t)
  Eigen::VectorXd kp;  // (m) [1/s^2] per reference coordinate
  Eigen::VectorXd kd;  // (m) [1/s]
  // Below this ratio of the smallest to the largest LU pivot the system is singular (a singular task
  // Jacobian, a reference on passive joints): compute() reports a simulation failure.
  double min_pivot_ratio = 1e-10;
};

class ComputedTorque final : public core::Controller {
 public:
  // Throws core::ConfigError naming the inconsistent sizes or the missing reference.
  explicit ComputedTorque(ComputedTorqueParams params);

  std::string name() const override { return "computed_torque"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  core::ObservationRequest request() const override;
  // Checks the model: joints, equality constraints (joint equalities only), a square system.
  void configure(const core::ModelTerms& model) override;
  // e_<joint> (joint reference) or e_<x|y|z> (a point, world axes): the error y_d - y.
  std::vector<core::SignalSpec> signals() const override;
  std::vector<double> breakpoints() const override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  const core::Reference& reference() const { return p_.point ? *p_.point->reference : *p_.joint_reference; }

  ComputedTorqueParams p_;
  int m_ = 0;        // reference coordinates
  int nv_ = 0, na_ = 0, ne_ = 0;
  JointSet joints_;  // joint reference only
  std::vector<int> actuated_dofs_;
  std::vector<std::string> signal_names_, signal_units_;
  // Joint equalities of the controller model: q1 = poly(q2) (dof indices; obj2 -1: q1 = constant).
  struct JointEquality {
    int dof1, qpos1, dof2, qpos2;
    double coef[5];
  };
  std::vector<JointEquality> equalities_;
  Eigen::VectorXd yd_, vd_, ad_, r_;       // (m)
  Eigen::MatrixXd K_;                      // (nv + m + ne) square system
  Eigen::VectorXd rhs_, sol_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace robosim::controllers
