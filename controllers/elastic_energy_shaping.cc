#include "controllers/elastic_energy_shaping.h"

#include <cmath>

#include "core/errors.h"

namespace robosim::controllers {

ElasticEnergyShaping::ElasticEnergyShaping(ElasticEnergyShapingParams params) : p_(params) {
  const auto bad = [](double v) { return !(v > 0) || !std::isfinite(v); };
  if (bad(p_.beta)) throw core::ConfigError("elastic_energy_shaping: beta must be finite and > 0, got " + std::to_string(p_.beta));
  if (bad(p_.mu)) throw core::ConfigError("elastic_energy_shaping: mu must be finite and > 0, got " + std::to_string(p_.mu));
  if (!(p_.dls_speed >= 0) || !std::isfinite(p_.dls_speed)) {
    throw core::ConfigError("elastic_energy_shaping: dls_speed must be finite and >= 0, got " + std::to_string(p_.dls_speed));
  }
}

void ElasticEnergyShaping::configure(const core::ModelTerms& model) {
  if (model.nv() > kMaxDofs) {
    throw core::ConfigError("elastic_energy_shaping handles up to " + std::to_string(kMaxDofs) + " dofs, the robot has " +
                            std::to_string(model.nv()));
  }
  motors_.clear();
  links_.clear();
  for (int i = 0; i < model.nv(); ++i) (model.actuated()[i] ? motors_ : links_).push_back(i);
  if (motors_.empty() || links_.empty()) {
    throw core::ConfigError(
        "elastic_energy_shaping needs actuated dofs (the motors) driving passive ones (the links) through springs; "
        "this robot has " + std::to_string(motors_.size()) + " actuated and " + std::to_string(links_.size()) + " passive");
  }
  Mqd_.setZero(model.nv());
}

std::vector<core::SignalSpec> ElasticEnergyShaping::signals() const {
  return {{"T_tot_model", "J", "total kinetic energy 1/2 x'^T M x' of the controller model (links and motors)"},
          {"motor_speed", "rad/s", "|theta'|, the norm of the actuated dofs' velocities"},
          {"dls", "", "1 while the damped least-squares factor is in use (|theta'| < dls_speed), else 0"}};
}

void ElasticEnergyShaping::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  const core::ModelTerms& m = *obs.model;
  Mqd_.noalias() = m.M() * obs.qd;
  // The links' share: q̇^T (tau_J - g + (beta/2) (M ẋ)_q), tau_J = the springs' force on the links.
  double s = 0;
  for (int i : links_) s += obs.qd[i] * (m.passive()[i] - m.gravity()[i] + 0.5 * p_.beta * Mqd_[i]);
  double w2 = 0;
  for (int i : motors_) w2 += obs.qd[i] * obs.qd[i];
  const double w = std::sqrt(w2);
  const bool dls = w < p_.dls_speed;
  // F(θ̇) = θ̇ / (|θ̇|^2 [+ mu_eff^2]); at θ̇ = 0 exactly it is 0 either way.
  const double denom = dls ? w2 + p_.mu * p_.mu * (1 - w2 / (p_.dls_speed * p_.dls_speed)) : w2;
  const double f = denom > 0 ? s / denom : 0.0;
  out.command.value.setZero();
  for (int i : motors_) {
    // tau_J on a motor is minus the spring's force on it.
    out.command.value[i] = -m.passive()[i] + m.gravity()[i] - 0.5 * p_.beta * Mqd_[i] - f * obs.qd[i];
  }
  out.signals[0] = 0.5 * obs.qd.dot(Mqd_);
  out.signals[1] = w;
  out.signals[2] = dls ? 1.0 : 0.0;
}

}  // namespace robosim::controllers
