// Kinematic tracking in a task frame (seed 002 ex. 3, eq. (8); seed 004 ex. 3, eq. (20), with the
// rotating frame's term derived anew, see docs/seed-errata.md): joint velocities
//   q̇ = J#(q) ( ṗ_d + (R K R^T - Omega) e ),   e = p_d - p,   Omega = Ṙ R^T,
// so that the task-frame error e_R = R^T e obeys ė_R = -K e_R, decoupled, for any robot with
// m <= n (J# the minimum-norm inverse). A fixed frame has Omega = 0.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/task_jacobian.h"
#include "core/controller.h"
#include "core/reference.h"
#include "core/task_frame.h"

namespace robosim::controllers {

struct KinematicTaskFrameParams {
  std::string frame = "ee";  // site or body of the controller model whose origin is the task point
  std::vector<int> task_axes;  // world coordinates of that point: {0, 1} = (x, y)
  Eigen::VectorXd k;  // (m) gains [1/s] along the task-frame axes
  std::shared_ptr<const core::Reference> reference;   // p_d(t), dim m
  std::shared_ptr<const core::TaskFrame> task_frame;  // R(t), Omega(t), dim m
  std::vector<std::string> axis_names;  // task-frame axes in signal names (e_<name>); default 1, 2, ...
  double min_singular_value = 1e-6;  // [m/rad]: below it compute() reports a singularity
};

class KinematicTaskFrame final : public KinematicTaskController {
 public:
  // Throws core::ConfigError naming inconsistent sizes or values.
  explicit KinematicTaskFrame(KinematicTaskFrameParams params);
  std::string name() const override { return "kinematic_task_frame"; }
  // p_<x|y|z>, pd_<x|y|z>, e_<x|y|z> (world), e_<axis name> (task frame), sigma_min (of J)
  std::vector<core::SignalSpec> signals() const override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  KinematicTaskFrameParams p_;
  Eigen::VectorXd pd_, vd_, ad_;  // reference outputs (m)
  Eigen::MatrixXd R_, Omega_;     // task frame (m x m)
};

}  // namespace robosim::controllers
