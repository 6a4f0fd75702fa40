// Minimum-norm task velocity (seed 004 ex. 2d): joint velocities
//   q̇ = J#(q) v(t) + (I - J# J) z(t),
// J# = J^T (J J^T)^{-1}: the smallest q̇ that realizes the task velocity v, plus a null-space
// velocity z (projected, so it never moves the task). Open loop in position: the task's own rate.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/task_jacobian.h"
#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

struct MinNormVelocityParams {
  std::string frame = "ee";
  std::vector<int> task_axes;  // 0-2: the frame origin's linear velocity (world), 3-5: angular velocity
  std::shared_ptr<const core::Reference> task_velocity;  // v(t): its first derivative output, dim m
  std::shared_ptr<const core::Reference> null_velocity;  // z(t): its first derivative output, dim n; null = 0
  double min_singular_value = 1e-6;
};

class MinNormVelocity final : public KinematicTaskController {
 public:
  explicit MinNormVelocity(MinNormVelocityParams params);
  std::string name() const override { return "min_norm_velocity"; }
  void configure(const core::ModelTerms& model) override;
  // v_<axis> (commanded task velocity), sigma_min
  std::vector<core::SignalSpec> signals() const override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  MinNormVelocityParams p_;
  Eigen::VectorXd x_, v_, a_;      // task reference outputs (m)
  Eigen::VectorXd zx_, z_, za_;    // null-space reference outputs (n)
};

}  // namespace robosim::controllers
