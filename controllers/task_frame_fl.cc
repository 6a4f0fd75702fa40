#include "controllers/task_frame_fl.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace robosim::controllers {

namespace {
std::string sz(long v) { return std::to_string(v); }

// Smallest eigenvalue of a symmetric positive semi-definite matrix of size 1..3, in
// closed form (a general eigensolver costs more than the rest of compute()).
template <class Mat>
double smallestEigenvalue(const Mat& A) {
  const long n = A.rows();
  if (n == 1) return A(0, 0);
  if (n == 2) {
    const double tr = A(0, 0) + A(1, 1), det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    return 0.5 * (tr - std::sqrt(std::max(0.0, tr * tr - 4 * det)));
  }
  // n == 3: trigonometric solution of the characteristic cubic.
  const double p1 = A(0, 1) * A(0, 1) + A(0, 2) * A(0, 2) + A(1, 2) * A(1, 2);
  const double q = A.trace() / 3;
  const double p2 = (A(0, 0) - q) * (A(0, 0) - q) + (A(1, 1) - q) * (A(1, 1) - q) + (A(2, 2) - q) * (A(2, 2) - q) + 2 * p1;
  const double p = std::sqrt(p2 / 6);
  if (p == 0) return q;
  Eigen::Matrix3d B = (A - q * Eigen::Matrix3d::Identity()) / p;
  const double r = std::clamp(B.determinant() / 2, -1.0, 1.0);
  const double phi = std::acos(r) / 3;
  return q + 2 * p * std::cos(phi + 2 * M_PI / 3);
}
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
  for (auto* v : {&pd_, &vd_, &ad_}) v->setZero(m_);
  for (auto* v : {&pos_, &vel_, &e_, &ed_, &eR_, &edR_, &a_, &x_, &jdqd_}) v->setZero(m_);
  R_ = p_.R;
  kp_ = p_.kp;
  kd_ = p_.kd;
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
  // Small products: coefficient-wise (lazy) evaluation beats the general GEMV kernels.
  vel_.noalias() = J_.lazyProduct(obs.qd);
  e_ = pd_ - pos_;
  ed_ = vd_ - vel_;
  eR_.noalias() = R_.transpose().lazyProduct(e_);
  edR_.noalias() = R_.transpose().lazyProduct(ed_);
  a_.noalias() = R_.transpose().lazyProduct(ad_);  // R^T p̈_d
  a_.array() += kd_.array() * edR_.array() + kp_.array() * eR_.array();
  x_.noalias() = R_.lazyProduct(a_);
  x_ -= jdqd_;

  JtJ_.noalias() = J_.transpose().lazyProduct(J_);
  const double smin = p_.min_singular_value;
  if (!(smallestEigenvalue(JtJ_) >= smin * smin)) {
    cmd.failure = "task Jacobian is singular";
    cmd.value.setZero();
    return;
  }
  // J is square with m <= 3 rows: fixed-size cofactor inverses are exact and far cheaper
  // than a general factorization at this size.
  switch (m_) {
    case 1: aq_[0] = x_[0] / J_(0, 0); break;
    case 2: aq_ = Eigen::Matrix2d(J_).inverse() * Eigen::Vector2d(x_); break;
    default: aq_ = Eigen::Matrix3d(J_).inverse() * Eigen::Vector3d(x_); break;
  }
  cmd.value.noalias() = T.M().lazyProduct(aq_);
  cmd.value += T.bias();
  cmd.failure = nullptr;
}

}  // namespace robosim::controllers
