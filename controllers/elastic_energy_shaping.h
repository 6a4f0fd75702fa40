// Total kinetic-energy shaping through the motors of a robot with elastic joints (seed 003 ex. 2c,
// eq. (33)), for any model whose actuated dofs (the motors, theta) drive the passive ones (the
// links, q) through springs. With x = (q, theta), Ṫ_tot = q̇^T (tau_J - g) + θ̇^T (tau - tau_J) by the
// skew symmetry of Ṁ - 2C, and
//   tau = tau_J + g_m - (beta/2) (M ẋ)_m - F(θ̇) q̇^T (tau_J - g + (beta/2) (M ẋ)_q)
// gives Ṫ_tot = -beta T_tot whenever F(θ̇) = θ̇ / |θ̇|^2, i.e. θ̇^T F = 1. tau_J is read from the
// controller model's passive forces (its springs), g_m is the motors' own gravity (0 for rotors on
// their axes). Near θ̇ = 0 that factor diverges: below |θ̇| = dls_speed the damped least-squares
// factor θ̇ / (|θ̇|^2 + mu_eff^2) replaces it, with the damping faded in as the speed drops,
// mu_eff^2 = mu^2 (1 - |θ̇|^2 / dls_speed^2), so that the factor stays continuous (the damping schedule
// of singularity-robust inverses); there Ṫ_tot = -beta T_tot holds only approximately. A damping much
// smaller than the motor speeds the step resolves makes the loop stiff: the motor speed then obeys
// σ̇ ≈ -σ S / (M_m (σ^2 + mu_eff^2)), S the links' share, with rates up to S / (M_m mu^2).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/task_jacobian.h"
#include "core/controller.h"

namespace robosim::controllers {

struct ElasticEnergyShapingParams {
  double beta = 1;         // [1/s] decay rate of the total kinetic energy, > 0
  double mu = 1;         // [rad/s] damping of the least-squares factor at θ̇ = 0, > 0
  double dls_speed = 1;  // [rad/s] the damped factor is used while |θ̇| < dls_speed, >= 0
};

class ElasticEnergyShaping final : public core::Controller {
 public:
  // Throws core::ConfigError for a non-positive or non-finite beta or mu, a negative dls_speed.
  explicit ElasticEnergyShaping(ElasticEnergyShapingParams params);
  std::string name() const override { return "elastic_energy_shaping"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  // Throws core::ConfigError unless some dofs are actuated (the motors) and some passive (the links).
  void configure(const core::ModelTerms& model) override;
  // T_tot_model (1/2 ẋ^T M ẋ of the controller model), motor_speed |θ̇|, dls (1 while the damped
  // factor is in use, else 0)
  std::vector<core::SignalSpec> signals() const override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  ElasticEnergyShapingParams p_;
  std::vector<int> motors_, links_;  // actuated and passive dofs
  DofVector Mqd_;                    // (nv) M ẋ
};

}  // namespace robosim::controllers
