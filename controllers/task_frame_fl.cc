#include "controllers/task_frame_fl.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/task_jacobian.h"
#include "core/errors.h"

namespace robosim::controllers {

namespace {
}  // namespace

TaskFrameFL::TaskFrameFL(TaskFrameFLParams params) : p_(std::move(params)) {
  m_ = static_cast<int>(p_.task_axes.size());
  if (m_ < 1 || m_ > 3) throw core::ConfigError("task_frame_fl: task_axes must name 1 to 3 axes, got " + std::to_string(m_));
  for (size_t i = 0; i < p_.task_axes.size(); ++i) {
    const int a = p_.task_axes[i];
    if (a < 0 || a > 2) throw core::ConfigError("task_frame_fl: task axis " + std::to_string(a) + " is not 0 (x), 1 (y) or 2 (z)");
    for (size_t j = 0; j < i; ++j) {
      if (p_.task_axes[j] == a) throw core::ConfigError("task_frame_fl: task axis " + std::to_string(a) + " repeated");
    }
  }
  if (p_.R.rows() != m_ || p_.R.cols() != m_) {
    throw core::ConfigError("task_frame_fl: R must be " + std::to_string(m_) + " x " + std::to_string(m_) + ", got " + std::to_string(p_.R.rows()) +
                                " x " + std::to_string(p_.R.cols()));
  }
  if (!(p_.R.transpose() * p_.R).isIdentity(1e-9)) throw core::ConfigError("task_frame_fl: R is not orthonormal");
  if (p_.kp.size() != m_ || p_.kd.size() != m_) {
    throw core::ConfigError("task_frame_fl: gains must have the task dimension: |kp| = " + std::to_string(p_.kp.size()) +
                                ", |kd| = " + std::to_string(p_.kd.size()) + ", m = " + std::to_string(m_));
  }
  if (!p_.kp.allFinite() || !p_.kd.allFinite()) throw core::ConfigError("task_frame_fl: gains must be finite");
  if (!(p_.min_singular_value > 0)) throw core::ConfigError("task_frame_fl: min_singular_value must be > 0");
  if (!p_.reference) throw core::ConfigError("task_frame_fl: no reference trajectory");
  if (p_.axis_names.empty()) {
    for (int i = 0; i < m_; ++i) p_.axis_names.push_back(std::to_string(i + 1));
  }
  if (static_cast<int>(p_.axis_names.size()) != m_) {
    throw core::ConfigError("task_frame_fl: axis_names must have the task dimension: " + std::to_string(p_.axis_names.size()) +
                            " names, m = " + std::to_string(m_));
  }
  if (p_.reference->dim() != m_) {
    throw core::ConfigError("task_frame_fl: reference has dimension " + std::to_string(p_.reference->dim()) +
                                ", the task " + std::to_string(m_));
  }
  for (auto* v : {&pd_, &vd_, &ad_}) v->setZero(m_);
  R3_.setZero();
  R3_.topLeftCorner(m_, m_) = p_.R;
  kp3_.setZero();
  kd3_.setZero();
  kp3_.head(m_) = p_.kp;
  kd3_.head(m_) = p_.kd;
}

void TaskFrameFL::configure(const core::ModelTerms& model) {
  if (model.nv() != m_) {
    throw core::ConfigError("task_frame_fl needs a square task Jacobian: task dimension " + std::to_string(m_) +
                            ", robot nv = " + std::to_string(model.nv()));
  }
  for (int i = 0; i < model.nv(); ++i) {
    if (!model.actuated()[i]) throw core::ConfigError("task_frame_fl needs every dof actuated; '" + model.dofName(i) + "' is passive");
  }
}

std::vector<core::SignalSpec> TaskFrameFL::signals() const {
  static const char* world[3] = {"x", "y", "z"};
  std::vector<core::SignalSpec> s;
  for (int i = 0; i < m_; ++i) s.push_back({std::string("p_") + world[p_.task_axes[i]], "m", "task point, world"});
  for (int i = 0; i < m_; ++i) s.push_back({std::string("pd_") + world[p_.task_axes[i]], "m", "desired task point, world"});
  for (int i = 0; i < m_; ++i) s.push_back({std::string("e_") + world[p_.task_axes[i]], "m", "error p_d - p, world"});
  for (int i = 0; i < m_; ++i) s.push_back({"e_" + p_.axis_names[i], "m", "error R^T (p_d - p), task frame"});
  return s;
}

void TaskFrameFL::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  // The task (and so the robot, J being square) has 1 to 3 dofs: fixed-size arithmetic
  // keeps every product unrolled and on the stack.
  switch (m_) {
    case 1: computeFixed<1>(obs, out); break;
    case 2: computeFixed<2>(obs, out); break;
    default: computeFixed<3>(obs, out); break;
  }
}

template <int N>
void TaskFrameFL::computeFixed(const core::Observation& obs, core::ControllerOutput& out) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  const core::ModelTerms& T = *obs.model;
  const core::Frame& F = T.frame(0);
  p_.reference->evaluate(obs.t, pd_, vd_, ad_);
  Vec pos, jdqd;
  Mat J;
  for (int i = 0; i < N; ++i) {
    const int a = p_.task_axes[i];
    pos[i] = F.p[a];
    jdqd[i] = F.Jdot_qd[a];
    J.row(i) = F.J.row(a).template head<N>();
  }
  const auto R = R3_.template topLeftCorner<N, N>();
  const Vec e_R = R.transpose() * (pd_.template head<N>() - pos);
  const Vec ed_R = R.transpose() * (vd_.template head<N>() - J * obs.qd.template head<N>());
  const Vec a = R.transpose() * ad_.template head<N>() + kd3_.template head<N>().cwiseProduct(ed_R) +
                kp3_.template head<N>().cwiseProduct(e_R);
  const Vec x = R * a - jdqd;
  const Vec e_W = pd_.template head<N>() - pos;
  for (int i = 0; i < N; ++i) {
    out.signals[i] = pos[i];
    out.signals[N + i] = pd_[i];
    out.signals[2 * N + i] = e_W[i];
    out.signals[3 * N + i] = e_R[i];
  }

  const double smin = p_.min_singular_value;
  if (!(smallestEigenvalue(Mat(J.transpose() * J)) >= smin * smin)) {
    out.failure = "task Jacobian is singular";
    out.command.value.setZero();
    return;
  }
  // Fixed-size cofactor inverse: exact and cheaper than a factorization at this size.
  const Vec aq = J.inverse() * x;
  out.command.value.template head<N>() = T.M().template topLeftCorner<N, N>() * aq + T.bias().template head<N>() -
                                         T.passive().template head<N>();
}

}  // namespace robosim::controllers
