// Task-frame feedback linearization (seed 000 ex. 2, eqs. (4)-(8)), for any robot whose
// task Jacobian is square:
//   u = M(q) J^{-1}(q) ( R a - J̇(q) q̇ ) + c(q, q̇) + g(q),
//   a = R^T p̈_d + K_D R^T (ṗ_d - ṗ) + K_P R^T (p_d - p),
// so that in the task frame R = (t n ...) every error component obeys
//   ë_i + kd_i ė_i + kp_i e_i = 0, decoupled.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "controllers/controller.h"
#include "sim/trajectory.h"

namespace robosim::controllers {

struct TaskFrameFLParams {
  // Below this smallest singular value of the task Jacobian [m/rad or m/m] the command
  // would be unbounded: compute() reports a singularity instead.
  double min_singular_value = 1e-6;
  // World coordinates of the controller model's point forming the task: {0, 1} = (x, y).
  std::vector<int> task_axes;
  // (m x m) orthonormal; column i = task axis i in world (task) coordinates.
  Eigen::MatrixXd R;
  Eigen::VectorXd kp;  // (m) proportional gains [1/s^2], per task axis
  Eigen::VectorXd kd;  // (m) derivative gains [1/s], per task axis
  std::shared_ptr<const sim::TaskReference> reference;  // desired point trajectory, dim m
};

class TaskFrameFL final : public Controller {
 public:
  // Throws std::invalid_argument naming the inconsistent sizes or values.
  explicit TaskFrameFL(TaskFrameFLParams params);

  std::string name() const override { return "task_frame_fl"; }
  CommandKind commandKind() const override { return CommandKind::kTorque; }
  void reset(const Observation& first) override;
  void compute(const Observation& obs, Command& cmd) override;


 private:
  template <int N>
  void computeFixed(const Observation& obs, Command& cmd);

  TaskFrameFLParams p_;
  int m_;
  // R, kp, kd padded to 3 so that compute() can take fixed-size corners of them.
  Eigen::Matrix3d R3_;
  Eigen::Vector3d kp3_, kd3_;
  Eigen::VectorXd pd_, vd_, ad_;  // reference outputs (TaskReference writes VectorXd)
};

}  // namespace robosim::controllers
