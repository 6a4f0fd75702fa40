// Kinetic-energy shaping (seed 003 ex. 2a, eq. (17)): tau = g(q) - passive - (alpha/2) M(q) q̇.
// With C from the Christoffel symbols, Ṫ = q̇^T (tau - g + passive) = -(alpha/2) q̇^T M q̇ = -alpha T,
// so the kinetic energy decays as T(0) exp(-alpha t) while gravity (and any spring or damper of
// the model) is cancelled. Every dof actuated.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/controller.h"

namespace robosim::controllers {

struct EnergyShapingParams {
  double alpha = 1;  // [1/s] decay rate of the kinetic energy, > 0
};

class EnergyShaping final : public core::Controller {
 public:
  // Throws core::ConfigError for alpha <= 0 or not finite.
  explicit EnergyShaping(EnergyShapingParams params);
  std::string name() const override { return "energy_shaping"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  void configure(const core::ModelTerms& model) override;
  // T_model: the kinetic energy 1/2 q̇^T M q̇ of the controller model [J]
  std::vector<core::SignalSpec> signals() const override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;

 private:
  EnergyShapingParams p_;
  Eigen::VectorXd Mqd_;  // (nv) scratch
};

}  // namespace robosim::controllers
