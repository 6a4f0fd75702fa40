// Projected-gradient null-space optimisation (seed 000 ex. 1, eq. (1)): joint velocities
//   q̇ = J#(q) ( ṗ_d + k_task e ) - alpha (I - J# J) ∇H(q),   e = p_d - p,
// descend H inside the self-motion manifold of the task without moving the task point. With
// k_task = 0 (the seed's law) the task is held only by the projector: any drift (integration,
// rounding) stays uncorrected; k_task > 0 adds a task-error correction. H is the joint-range
// function H(q) = 1/(2N) sum ((q_i - q̄_i)/(q_max,i - q_min,i))^2, q̄ the range's centre.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/task_jacobian.h"
#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

struct NullSpaceGradientParams {
  std::string frame = "ee";
  std::vector<int> task_axes;                         // world coordinates held: {0, 1} = (x, y)
  std::shared_ptr<const core::Reference> reference;   // p_d(t), dim m (a constant point to hold it)
  Eigen::VectorXd q_min, q_max;                       // (n) joint range of H [rad | m]
  double alpha = 1;                                   // gradient step [1/s]
  double k_task = 0;                                  // task-error correction [1/s]; 0 = the seed's law
  double min_singular_value = 1e-6;
};

class NullSpaceGradient final : public KinematicTaskController {
 public:
  explicit NullSpaceGradient(NullSpaceGradientParams params);
  std::string name() const override { return "null_space_gradient"; }
  void configure(const core::ModelTerms& model) override;
  // H, e_<x|y|z> (task error, world), grad_norm |∇H|, proj_grad_norm |P ∇H|, sigma_min
  std::vector<core::SignalSpec> signals() const override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  NullSpaceGradientParams p_;
  Eigen::VectorXd pd_, vd_, ad_;
};

}  // namespace robosim::controllers
