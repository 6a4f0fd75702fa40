#include "controllers/min_norm_velocity.h"

#include "core/errors.h"

namespace robosim::controllers {

MinNormVelocity::MinNormVelocity(MinNormVelocityParams params)
    : KinematicTaskController("min_norm_velocity", params.frame, params.task_axes, 5, params.min_singular_value),
      p_(std::move(params)) {
  const std::string& who = who_;
  if (!p_.task_velocity || p_.task_velocity->dim() != m_) {
    throw core::ConfigError(who + ": needs a task velocity reference of the task dimension " + std::to_string(m_));
  }
  for (auto* v : {&x_, &v_, &a_}) v->setZero(m_);
}

void MinNormVelocity::configure(const core::ModelTerms& model) {
  KinematicTaskController::configure(model);
  if (p_.null_velocity && p_.null_velocity->dim() != n_) {
    throw core::ConfigError("min_norm_velocity: the null-space velocity has dimension " +
                            std::to_string(p_.null_velocity->dim()) + ", the robot nv = " + std::to_string(n_));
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
  p_.task_velocity->evaluate(obs.t, x_, v_, a_);
  if (p_.null_velocity) p_.null_velocity->evaluate(obs.t, zx_, z_, za_);
  const bool regular = factor(obs);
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
