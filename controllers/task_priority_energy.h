// Task priority with kinetic-energy shaping as the secondary objective (seed 003 ex. 2b): the
// torque that realizes a primary task acceleration exactly,
//   J M^{-1} (tau - n) + J̇ q̇ = a,   a = ÿ_d + K_D (ẏ_d - ẏ) + K_P (y_d - y),   n = c + g - passive,
// closest to the energy-shaping torque tau_N = g - passive - (alpha/2) M q̇ in one of three norms:
//   kInertiaSquared  eq. (23): tau = tau_N + M J# r                  minimizes 1/2 |tau - tau_N|^2 in M^{-2}
//   kIdentity        eq. (26): tau = tau_N + (J M^{-1})# r           minimizes 1/2 |tau - tau_N|^2
//   kInverseInertia  eq. (28): tau = tau_N + J^T (J M^{-1} J^T)^{-1} r  minimizes 1/2 |tau - tau_N|^2 in M^{-1}
// with r = a - J̇ q̇ + J M^{-1} (n - tau_N). The task error e = y_d - y then obeys
// ë + K_D ė + K_P e = 0 for every norm; the norms differ in what they do in the null space.
// A position task of one frame (m <= 3 world axes, m <= n), every dof actuated.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/task_jacobian.h"
#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

enum class TorqueNorm {
  kIdentity,         // eq. (26), cost H1
  kInertiaSquared,   // eq. (23), cost H2
  kInverseInertia,   // eq. (28), cost H3
};
// "identity (26)", "inverse inertia squared (23)", "inverse inertia (28)"
const char* torqueNormName(TorqueNorm norm);

struct TaskPriorityEnergyParams {
  std::string frame = "ee";      // site or body of the controller model whose origin is the task point
  std::vector<int> task_axes;    // world coordinates of that point: {0, 2} = (x, z)
  std::shared_ptr<const core::Reference> reference;  // y_d(t), dim m
  Eigen::VectorXd kp, kd;        // (m) task PD gains [1/s^2], [1/s], >= 0
  double alpha = 1;              // [1/s] energy-shaping rate of the secondary torque, > 0
  TorqueNorm norm = TorqueNorm::kInertiaSquared;
  double min_singular_value = 1e-6;  // [m/rad]: below it compute() reports a singularity
};

class TaskPriorityEnergy final : public core::Controller {
 public:
  // Throws core::ConfigError naming inconsistent sizes or values.
  explicit TaskPriorityEnergy(TaskPriorityEnergyParams params);
  std::string name() const override { return "task_priority_energy"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  core::ObservationRequest request() const override { return {{p_.frame}, {}, false}; }
  // Throws core::ConfigError unless m <= n <= kMaxDofs and every dof is actuated.
  void configure(const core::ModelTerms& model) override;
  // yd_<axis>, e_<axis> (y_d - y), a_<axis> (commanded task acceleration), H (the applied torque's
  // cost in the chosen norm), T_model (kinetic energy of the controller model)
  std::vector<core::SignalSpec> signals() const override;
  std::vector<double> breakpoints() const override { return p_.reference->breakpoints(); }
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  using TaskSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxTaskDim>;  // (m x m)
  TaskPriorityEnergyParams p_;
  int m_ = 0, n_ = 0;
  TaskVector yd_, vd_, ad_, y_, a_, r_, w_;
  TaskMatrix J_, A_;  // task rows of the Jacobian, J M^{-1}
  TaskSquare S_;      // the m x m matrix inverted by the chosen norm
  Eigen::LLT<DofMatrix> M_llt_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDofs, kMaxTaskDim> MinvJt_;  // (n x m) M^{-1} J^T
  DofVector tau_N_, d_, Mqd_, v_;
};

}  // namespace robosim::controllers
