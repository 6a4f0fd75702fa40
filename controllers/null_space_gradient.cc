#include "controllers/null_space_gradient.h"

#include <cmath>

#include "core/errors.h"

namespace robosim::controllers {

NullSpaceGradient::NullSpaceGradient(NullSpaceGradientParams params)
    : KinematicTaskController("null_space_gradient", params.frame, params.task_axes, 2, params.min_singular_value),
      p_(std::move(params)) {
  const std::string& who = who_;
  if (!p_.reference || p_.reference->dim() != m_) throw core::ConfigError(who + ": needs a reference of the task dimension " + std::to_string(m_));
  if (p_.q_min.size() != p_.q_max.size() || p_.q_min.size() == 0) throw core::ConfigError(who + ": q_min and q_max need one entry per dof");
  if (!p_.q_min.allFinite() || !p_.q_max.allFinite() || !((p_.q_max - p_.q_min).minCoeff() > 0)) {
    throw core::ConfigError(who + ": every joint range needs q_min < q_max, finite");
  }
  if (!(p_.alpha >= 0) || !std::isfinite(p_.alpha)) throw core::ConfigError(who + ": alpha must be finite and >= 0");
  if (!(p_.k_task >= 0) || !std::isfinite(p_.k_task)) throw core::ConfigError(who + ": k_task must be finite and >= 0");
  for (auto* v : {&pd_, &vd_, &ad_}) v->setZero(m_);
}

void NullSpaceGradient::configure(const core::ModelTerms& model) {
  KinematicTaskController::configure(model);
  if (n_ != p_.q_min.size() || model.nq() != n_) {
    throw core::ConfigError("null_space_gradient: the robot has nq = " + std::to_string(model.nq()) + ", nv = " +
                            std::to_string(n_) + "; the joint ranges have " + std::to_string(p_.q_min.size()) +
                            " entries and the task " + std::to_string(m_) + " (needs m <= n = nq <= " +
                            std::to_string(kMaxDofs) + ")");
  }
}

std::vector<core::SignalSpec> NullSpaceGradient::signals() const {
  std::vector<core::SignalSpec> s = {{"H", "", "joint-range function H(q)"}};
  for (int a : p_.task_axes) s.push_back({std::string("e_") + taskAxisName(a), "m", "task error p_d - p, world"});
  s.push_back({"grad_norm", "1/rad", "|grad H(q)|"});
  s.push_back({"proj_grad_norm", "1/rad", "|P grad H(q)|, the part the null space lets descend"});
  s.push_back({"sigma_min", "m/rad", "smallest singular value of the task Jacobian"});
  return s;
}

void NullSpaceGradient::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  const core::Frame& F = obs.model->frame(0);
  p_.reference->evaluate(obs.t, pd_, vd_, ad_);
  DofVector grad(n_), pgrad(n_), qd(n_);
  double H = 0;
  for (int i = 0; i < n_; ++i) {
    const double span = p_.q_max[i] - p_.q_min[i], r = (obs.q[i] - 0.5 * (p_.q_min[i] + p_.q_max[i])) / span;
    H += r * r;
    grad[i] = r / (span * n_);
  }
  H /= 2.0 * n_;
  TaskVector e(m_), v(m_);
  for (int i = 0; i < m_; ++i) e[i] = pd_[i] - F.p[p_.task_axes[i]];
  const bool regular = factor(obs);
  out.signals[0] = H;
  for (int i = 0; i < m_; ++i) out.signals[1 + i] = e[i];
  out.signals[1 + m_] = grad.norm();
  out.signals[3 + m_] = inv_.smallestSingularValue();
  out.command.value.setZero();
  if (!regular) {
    out.signals[2 + m_] = 0;
    out.failure = "task Jacobian is singular";
    return;
  }
  inv_.project(grad, pgrad);
  out.signals[2 + m_] = pgrad.norm();
  v = vd_ + p_.k_task * e;
  inv_.solve(v, qd);
  out.command.value.head(n_) = qd - p_.alpha * pgrad;
}

}  // namespace robosim::controllers
