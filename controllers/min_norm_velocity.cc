#include "controllers/min_norm_velocity.h"

#include "core/errors.h"

namespace robosim::controllers {

MinNormVelocity::MinNormVelocity(MinNormVelocityParams params) : p_(std::move(params)) {
  const std::string who = "min_norm_velocity";
  validateTaskAxes(p_.task_axes, 5, who);
  m_ = static_cast<int>(p_.task_axes.size());
  if (!p_.task_velocity || p_.task_velocity->dim() != m_) {
    throw core::ConfigError(who + ": needs a task velocity reference of the task dimension " + std::to_string(m_));
  }
  if (!(p_.min_singular_value > 0)) throw core::ConfigError(who + ": min_singular_value must be > 0");
  for (auto* v : {&x_, &v_, &a_}) v->setZero(m_);
}

void MinNormVelocity::configure(const core::ModelTerms& model) {
  n_ = model.nv();
  if (n_ < m_ || n_ > kMaxDofs) {
    throw core::ConfigError("min_norm_velocity needs m <= n <= " + std::to_string(kMaxDofs) + ": task dimension " +
                            std::to_string(m_) + ", robot nv = " + std::to_string(n_));
  }
  if (p_.null_velocity && p_.null_velocity->dim() != n_) {
    throw core::ConfigError("min_norm_velocity: the null-space velocity has dimension " +
                            std::to_string(p_.null_velocity->dim()) + ", the robot nv = " + std::to_string(n_));
  }
  for (int i = 0; i < n_; ++i) {
    if (!model.actuated()[i]) throw core::ConfigError("min_norm_velocity needs every dof actuated; '" + model.dofName(i) + "' is passive");
  }
  for (auto* v : {&zx_, &z_, &za_}) v->setZero(n_);
}

std::vector<core::SignalSpec> MinNormVelocity::signals() const {
  std::vector<core::SignalSpec> s;
  for (int a : p_.task_axes) s.push_back({std::string("v_") + taskAxisName(a), a < 3 ? "m/s" : "rad/s", "commanded task velocity"});
  s.push_back({"sigma_min", "", "smallest singular value of the task Jacobian"});
  return s;
}

void MinNormVelocity::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  const core::Frame& F = obs.model->frame(0);
  p_.task_velocity->evaluate(obs.t, x_, v_, a_);
  if (p_.null_velocity) p_.null_velocity->evaluate(obs.t, zx_, z_, za_);
  const bool regular = inv_.compute(F, p_.task_axes, n_, p_.min_singular_value);
  for (int i = 0; i < m_; ++i) out.signals[i] = v_[i];
  out.signals[m_] = inv_.smallestSingularValue();
  out.command.value.setZero();
  if (!regular) {
    out.failure = "task Jacobian is singular";
    return;
  }
  const TaskVector v = v_;
  const DofVector z = z_;
  DofVector qd(n_), pz(n_);
  inv_.solve(v, qd);
  inv_.project(z, pz);
  out.command.value.head(n_) = qd + pz;
}

}  // namespace robosim::controllers
