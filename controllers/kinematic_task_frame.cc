#include "controllers/kinematic_task_frame.h"

#include "controllers/gains.h"
#include "core/errors.h"

namespace robosim::controllers {

KinematicTaskFrame::KinematicTaskFrame(KinematicTaskFrameParams params)
    : KinematicTaskController("kinematic_task_frame", params.frame, params.task_axes, 2, params.min_singular_value),
      p_(std::move(params)) {
  const std::string& who = who_;
  requireGain(who, "k", p_.k, m_);
  if (!p_.reference || p_.reference->dim() != m_) throw core::ConfigError(who + ": needs a reference of the task dimension " + std::to_string(m_));
  if (!p_.task_frame || p_.task_frame->dim() != m_) throw core::ConfigError(who + ": needs a task frame of the task dimension " + std::to_string(m_));
  if (p_.axis_names.empty()) {
    for (int i = 0; i < m_; ++i) p_.axis_names.push_back(std::to_string(i + 1));
  }
  if (static_cast<int>(p_.axis_names.size()) != m_) throw core::ConfigError(who + ": axis_names must have the task dimension");
  for (auto* v : {&pd_, &vd_, &ad_}) v->setZero(m_);
  R_.setIdentity(m_, m_);
  Omega_.setZero(m_, m_);
}

std::vector<core::SignalSpec> KinematicTaskFrame::signals() const {
  std::vector<core::SignalSpec> s;
  for (int a : p_.task_axes) s.push_back({std::string("p_") + taskAxisName(a), "m", "task point, world"});
  for (int a : p_.task_axes) s.push_back({std::string("pd_") + taskAxisName(a), "m", "desired task point, world"});
  for (int a : p_.task_axes) s.push_back({std::string("e_") + taskAxisName(a), "m", "error p_d - p, world"});
  for (const auto& n : p_.axis_names) s.push_back({"e_" + n, "m", "error R^T (p_d - p), task frame"});
  s.push_back({"sigma_min", "m/rad", "smallest singular value of the task Jacobian"});
  return s;
}

void KinematicTaskFrame::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  const core::Frame& F = obs.model->frame(0);
  p_.reference->evaluate(obs.t, pd_, vd_, ad_);
  const bool frame_ok = p_.task_frame->evaluate(obs.t, R_, Omega_);
  TaskVector e(m_), eR(m_), v(m_);
  for (int i = 0; i < m_; ++i) e[i] = pd_[i] - F.p[p_.task_axes[i]];
  eR.noalias() = R_.transpose() * e;
  const bool regular = factor(obs);
  for (int i = 0; i < m_; ++i) {
    out.signals[i] = F.p[p_.task_axes[i]];
    out.signals[m_ + i] = pd_[i];
    out.signals[2 * m_ + i] = e[i];
    out.signals[3 * m_ + i] = eR[i];
  }
  out.signals[4 * m_] = inv_.smallestSingularValue();
  out.command.value.setZero();
  if (!frame_ok) {
    out.failure = "task frame undefined (the reference is at rest)";
    return;
  }
  if (!regular) {
    out.failure = "task Jacobian is singular";
    return;
  }
  const TaskVector ke = p_.k.cwiseProduct(eR);
  v = vd_;
  v.noalias() += R_ * ke;
  v.noalias() -= Omega_ * e;
  DofVector qd(n_);
  inv_.solve(v, qd);
  out.command.value.head(n_) = qd;
}

}  // namespace robosim::controllers
