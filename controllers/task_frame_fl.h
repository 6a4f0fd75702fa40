// Task-frame feedback linearization (seed 000 ex. 2, eqs. (4)-(8)), for any fully actuated robot
// whose task Jacobian is square:
//   u = M(q) J^{-1}(q) ( R a - J̇(q) q̇ ) + c(q, q̇) + g(q) - passive,
//   a = R^T p̈_d + K_D R^T (ṗ_d - ṗ) + K_P R^T (p_d - p),
// so that in the task frame R = (t n ...) every error component obeys
//   ë_i + kd_i ė_i + kp_i e_i = 0, decoupled.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

struct TaskFrameFLParams {
  std::string frame = "ee";   // site or body of the controller model whose origin is the task point
  // World coordinates of that point forming the task: {0, 1} = (x, y).
  std::vector<int> task_axes;
  // (m x m) orthonormal; column i = task axis i in the coordinates of task_axes.
  Eigen::MatrixXd R;
  Eigen::VectorXd kp;  // (m) proportional gains [1/s^2], per task axis
  Eigen::VectorXd kd;  // (m) derivative gains [1/s], per task axis
  std::shared_ptr<const core::Reference> reference;  // desired point trajectory, dim m
  // Names of the task axes in signal names (e_<name>); default "1", "2", ...
  std::vector<std::string> axis_names;
  // Below this smallest singular value of the task Jacobian [m/rad or m/m] the command would be
  // unbounded: compute() reports a singularity instead.
  double min_singular_value = 1e-6;
};

class TaskFrameFL final : public core::Controller {
 public:
  // Throws core::ConfigError naming the inconsistent sizes or values.
  explicit TaskFrameFL(TaskFrameFLParams params);

  std::string name() const override { return "task_frame_fl"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  core::ObservationRequest request() const override { return {{p_.frame}, {}, false}; }
  void configure(const core::ModelTerms& model) override;
  // p_<x|y|z>, pd_<x|y|z>, e_<x|y|z> in world coordinates, e_<axis name> in the task frame.
  std::vector<core::SignalSpec> signals() const override;
  std::vector<double> breakpoints() const override { return p_.reference->breakpoints(); }
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  template <int N>
  void computeFixed(const core::Observation& obs, core::ControllerOutput& out);

  TaskFrameFLParams p_;
  int m_;
  // R, kp, kd padded to 3 so that compute() can take fixed-size corners of them.
  Eigen::Matrix3d R3_;
  Eigen::Vector3d kp3_, kd3_;
  Eigen::VectorXd pd_, vd_, ad_;  // reference outputs (Reference writes VectorXd)
};

}  // namespace robosim::controllers
