#include "controllers/task_frame_fl.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace robosim::controllers {

namespace {
std::string sz(long v) { return std::to_string(v); }
}  // namespace

TaskFrameFL::TaskFrameFL(TaskFrameFLParams params) : p_(std::move(params)) {
  m_ = static_cast<int>(p_.task_axes.size());
  if (m_ < 1 || m_ > 3) throw std::invalid_argument("task_frame_fl: task_axes must name 1 to 3 axes, got " + sz(m_));
  for (size_t i = 0; i < p_.task_axes.size(); ++i) {
    const int a = p_.task_axes[i];
    if (a < 0 || a > 2) throw std::invalid_argument("task_frame_fl: task axis " + sz(a) + " is not 0 (x), 1 (y) or 2 (z)");
    for (size_t j = 0; j < i; ++j) {
      if (p_.task_axes[j] == a) throw std::invalid_argument("task_frame_fl: task axis " + sz(a) + " repeated");
    }
  }
  if (p_.R.rows() != m_ || p_.R.cols() != m_) {
    throw std::invalid_argument("task_frame_fl: R must be " + sz(m_) + " x " + sz(m_) + ", got " + sz(p_.R.rows()) +
                                " x " + sz(p_.R.cols()));
  }
  if (!(p_.R.transpose() * p_.R).isIdentity(1e-9)) throw std::invalid_argument("task_frame_fl: R is not orthonormal");
  if (p_.kp.size() != m_ || p_.kd.size() != m_) {
    throw std::invalid_argument("task_frame_fl: gains must have the task dimension: |kp| = " + sz(p_.kp.size()) +
                                ", |kd| = " + sz(p_.kd.size()) + ", m = " + sz(m_));
  }
  if (!p_.kp.allFinite() || !p_.kd.allFinite()) throw std::invalid_argument("task_frame_fl: gains must be finite");
  if (!(p_.min_singular_value > 0)) throw std::invalid_argument("task_frame_fl: min_singular_value must be > 0");
  if (!p_.reference) throw std::invalid_argument("task_frame_fl: no reference trajectory");
  if (p_.reference->dim() != m_) {
    throw std::invalid_argument("task_frame_fl: reference has dimension " + sz(p_.reference->dim()) +
                                ", the task " + sz(m_));
  }
  for (auto* v : {&pd_, &vd_, &ad_, &pos_, &vel_, &e_, &ed_, &eR_, &edR_, &a_, &x_, &jdqd_}) v->setZero(m_);
}

void TaskFrameFL::reset(const Observation& first) {
  if (!first.terms) throw std::invalid_argument("task_frame_fl needs model terms");
  const int nv = first.terms->nv();
  if (nv != m_) {
    throw std::invalid_argument("task_frame_fl needs a square task Jacobian: task dimension " + sz(m_) +
                                ", robot nv = " + sz(nv));
  }
  J_.setZero(m_, nv);
  aq_.setZero(nv);
  JtJ_.setZero(m_, m_);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(m_);
  eig_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m_);
}

void TaskFrameFL::compute(const Observation& obs, Command& cmd) {
  const sim::ModelTerms& T = *obs.terms;
  p_.reference->evaluate(obs.t, pd_, vd_, ad_);
  for (int i = 0; i < m_; ++i) {
    const int a = p_.task_axes[i];
    pos_[i] = T.p()[a];
    jdqd_[i] = T.Jdot_qd()[a];
    J_.row(i) = T.J().row(a);
  }
  vel_.noalias() = J_ * obs.qd;
  e_ = pd_ - pos_;
  ed_ = vd_ - vel_;
  eR_.noalias() = p_.R.transpose() * e_;
  edR_.noalias() = p_.R.transpose() * ed_;
  a_.noalias() = p_.R.transpose() * ad_;  // R^T p̈_d
  a_.array() += p_.kd.array() * edR_.array() + p_.kp.array() * eR_.array();
  x_.noalias() = p_.R * a_;
  x_ -= jdqd_;

  // sigma_min(J)^2 = smallest eigenvalue of J^T J.
  JtJ_.noalias() = J_.transpose() * J_;
  eig_.compute(JtJ_, Eigen::EigenvaluesOnly);
  const double smin2 = eig_.eigenvalues()[0];
  if (!(smin2 >= p_.min_singular_value * p_.min_singular_value)) {
    cmd.failure = "task Jacobian is singular";
    cmd.value.setZero();
    return;
  }
  lu_.compute(J_);
  aq_ = lu_.solve(x_);
  cmd.value.noalias() = T.M() * aq_;
  cmd.value += T.bias();
  cmd.failure = nullptr;
}

}  // namespace robosim::controllers
