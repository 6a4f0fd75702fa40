#include "controllers/energy_shaping.h"

#include <cmath>

#include "core/errors.h"

namespace robosim::controllers {

EnergyShaping::EnergyShaping(EnergyShapingParams params) : p_(params) {
  if (!(p_.alpha > 0) || !std::isfinite(p_.alpha)) {
    throw core::ConfigError("energy_shaping: alpha must be finite and > 0, got " + std::to_string(p_.alpha));
  }
}

void EnergyShaping::configure(const core::ModelTerms& model) {
  for (int i = 0; i < model.nv(); ++i) {
    if (!model.actuated()[i]) throw core::ConfigError("energy_shaping needs every dof actuated; '" + model.dofName(i) + "' is passive");
  }
  Mqd_.setZero(model.nv());
}

std::vector<core::SignalSpec> EnergyShaping::signals() const {
  return {{"T_model", "J", "kinetic energy 1/2 q'^T M q' of the controller model"}};
}

void EnergyShaping::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  const core::ModelTerms& m = *obs.model;
  Mqd_.noalias() = m.M() * obs.qd;
  out.command.value = m.gravity() - m.passive() - 0.5 * p_.alpha * Mqd_;
  out.signals[0] = 0.5 * obs.qd.dot(Mqd_);
}

}  // namespace robosim::controllers
