#include "controllers/task_priority_energy.h"

#include <cmath>

#include "core/errors.h"

namespace robosim::controllers {

namespace {

// out = S^{-1} r for the symmetric positive definite (m x m) S, m <= 3: cofactors, exact and cheaper
// than a factorization at this size.
template <class Square, class Vec>
void solveSmall(const Square& S, const Vec& r, Vec& out) {
  switch (S.rows()) {
    case 1: out[0] = r[0] / S(0, 0); break;
    case 2: out = Eigen::Matrix2d(S).inverse() * Eigen::Vector2d(r); break;
    default: out = Eigen::Matrix3d(S).inverse() * Eigen::Vector3d(r); break;
  }
}
}  // namespace

const char* torqueNormName(TorqueNorm norm) {
  switch (norm) {
    case TorqueNorm::kIdentity: return "identity (26)";
    case TorqueNorm::kInertiaSquared: return "inverse inertia squared (23)";
    case TorqueNorm::kInverseInertia: return "inverse inertia (28)";
  }
  return "?";
}

TaskPriorityEnergy::TaskPriorityEnergy(TaskPriorityEnergyParams params) : p_(std::move(params)) {
  const std::string who = "task_priority_energy";
  validateTaskAxes(p_.task_axes, 2, who);
  m_ = static_cast<int>(p_.task_axes.size());
  if (!p_.reference) throw core::ConfigError(who + ": no task reference");
  if (p_.reference->dim() != m_) {
    throw core::ConfigError(who + ": reference has dimension " + std::to_string(p_.reference->dim()) + ", the task " + std::to_string(m_));
  }
  if (p_.kp.size() != m_ || p_.kd.size() != m_) {
    throw core::ConfigError(who + ": gains must have the task dimension: |kp| = " + std::to_string(p_.kp.size()) +
                            ", |kd| = " + std::to_string(p_.kd.size()) + ", m = " + std::to_string(m_));
  }
  if (!p_.kp.allFinite() || !p_.kd.allFinite() || (p_.kp.array() < 0).any() || (p_.kd.array() < 0).any()) {
    throw core::ConfigError(who + ": gains must be finite and >= 0");
  }
  if (!(p_.alpha > 0) || !std::isfinite(p_.alpha)) {
    throw core::ConfigError(who + ": alpha must be finite and > 0, got " + std::to_string(p_.alpha));
  }
  if (!(p_.min_singular_value > 0)) throw core::ConfigError(who + ": min_singular_value must be > 0");
  for (TaskVector* v : {&yd_, &vd_, &ad_, &y_, &a_, &r_, &w_}) v->setZero(m_);
}

void TaskPriorityEnergy::configure(const core::ModelTerms& model) {
  n_ = model.nv();
  if (n_ < m_ || n_ > kMaxDofs) {
    throw core::ConfigError("task_priority_energy needs m <= n <= " + std::to_string(kMaxDofs) + ": task dimension " + std::to_string(m_) +
                            ", robot nv = " + std::to_string(n_));
  }
  for (int i = 0; i < n_; ++i) {
    if (!model.actuated()[i]) {
      throw core::ConfigError("task_priority_energy needs every dof actuated; '" + model.dofName(i) + "' is passive");
    }
  }
  J_.setZero(m_, n_);
  A_.setZero(m_, n_);
  S_.setZero(m_, m_);
  MinvJt_.setZero(n_, m_);
  for (DofVector* v : {&tau_N_, &d_, &Mqd_, &v_}) v->setZero(n_);
}

std::vector<core::SignalSpec> TaskPriorityEnergy::signals() const {
  std::vector<core::SignalSpec> s;
  for (int a : p_.task_axes) s.push_back({std::string("yd_") + taskAxisName(a), "m", "task reference y_d, world"});
  for (int a : p_.task_axes) s.push_back({std::string("e_") + taskAxisName(a), "m", "task error y_d - y, world"});
  for (int a : p_.task_axes) {
    s.push_back({std::string("a_") + taskAxisName(a), "m/s^2", "commanded task acceleration y_d'' + KD e' + KP e"});
  }
  s.push_back({"H", "", std::string("cost 1/2 |tau - tau_N|^2 in the chosen norm, ") + torqueNormName(p_.norm)});
  s.push_back({"T_model", "J", "kinetic energy 1/2 q'^T M q' of the controller model"});
  return s;
}

void TaskPriorityEnergy::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  const core::ModelTerms& T = *obs.model;
  const core::Frame& F = T.frame(0);
  p_.reference->evaluate(obs.t, yd_, vd_, ad_);
  for (int i = 0; i < m_; ++i) {
    const int ax = p_.task_axes[i];
    y_[i] = F.p[ax];
    J_.row(i) = F.J.row(ax);
  }
  // Commanded task acceleration: the reference's plus PD on the task errors.
  w_.noalias() = J_ * obs.qd;  // ẏ
  for (int i = 0; i < m_; ++i) {
    a_[i] = ad_[i] + p_.kd[i] * (vd_[i] - w_[i]) + p_.kp[i] * (yd_[i] - y_[i]);
  }
  Mqd_.noalias() = T.M() * obs.qd;
  tau_N_ = T.gravity() - T.passive() - 0.5 * p_.alpha * Mqd_;
  // A = J M^{-1} from M X = J^T (m solves, not the full inverse).
  M_llt_.compute(T.M());
  MinvJt_ = M_llt_.solve(J_.transpose());
  A_ = MinvJt_.transpose();
  // n - tau_N = c + (alpha/2) M q̇ (g and the passive forces cancel).
  v_ = T.coriolis() + 0.5 * p_.alpha * Mqd_;
  for (int i = 0; i < m_; ++i) r_[i] = a_[i] - F.Jdot_qd[p_.task_axes[i]];
  r_.noalias() += A_ * v_;

  for (int i = 0; i < m_; ++i) {
    out.signals[i] = yd_[i];
    out.signals[m_ + i] = yd_[i] - y_[i];
    out.signals[2 * m_ + i] = a_[i];
  }
  out.signals[3 * m_ + 1] = 0.5 * obs.qd.dot(Mqd_);

  // sigma_min(J)^2 = the smallest eigenvalue of J J^T.
  S_.noalias() = J_ * J_.transpose();
  double lambda_min = 0;
  switch (m_) {
    case 1: lambda_min = S_(0, 0); break;
    case 2: lambda_min = smallestEigenvalue(Eigen::Matrix2d(S_)); break;
    default: lambda_min = smallestEigenvalue(Eigen::Matrix3d(S_)); break;
  }
  if (!(lambda_min >= p_.min_singular_value * p_.min_singular_value)) {
    out.failure = "task Jacobian is singular";
    out.command.value.setZero();
    out.signals[3 * m_] = 0;
    return;
  }
  // tau - tau_N = W^{-1} A^T (A W^{-1} A^T)^{-1} r: the weighted minimum-norm solution of A d = r.
  switch (p_.norm) {
    case TorqueNorm::kInertiaSquared:  // W = M^{-2}: d = M J^T (J J^T)^{-1} r
      solveSmall(S_, r_, w_);
      v_.noalias() = J_.transpose() * w_;
      d_.noalias() = T.M() * v_;
      break;
    case TorqueNorm::kIdentity:  // W = I: d = A^T (A A^T)^{-1} r
      S_.noalias() = A_ * A_.transpose();
      solveSmall(S_, r_, w_);
      d_.noalias() = A_.transpose() * w_;
      break;
    case TorqueNorm::kInverseInertia:  // W = M^{-1}: d = J^T (J M^{-1} J^T)^{-1} r
      S_.noalias() = A_ * J_.transpose();
      solveSmall(S_, r_, w_);
      d_.noalias() = J_.transpose() * w_;
      break;
  }
  out.command.value = tau_N_ + d_;
  double H = 0;
  switch (p_.norm) {
    case TorqueNorm::kIdentity: H = 0.5 * d_.squaredNorm(); break;
    case TorqueNorm::kInertiaSquared: v_ = M_llt_.solve(d_); H = 0.5 * v_.squaredNorm(); break;
    case TorqueNorm::kInverseInertia: v_ = M_llt_.solve(d_); H = 0.5 * d_.dot(v_); break;
  }
  out.signals[3 * m_] = H;
}

}  // namespace robosim::controllers
