#include "controllers/joint_velocity_tracking.h"

#include "controllers/gains.h"
#include "core/errors.h"

namespace robosim::controllers {

JointVelocityTracking::JointVelocityTracking(JointVelocityTrackingParams params) : p_(std::move(params)) {
  const std::string who = "joint_velocity_tracking";
  const auto n = static_cast<Eigen::Index>(p_.joints.size());
  if (n == 0) throw core::ConfigError(who + ": no joints");
  requireGain(who, "k", p_.k, n);
  if (!(p_.k.minCoeff() >= 0)) throw core::ConfigError(who + ": gains k must be >= 0");
  if (!p_.reference || p_.reference->dim() != n) {
    throw core::ConfigError(who + ": needs a reference with one coordinate per joint (" + std::to_string(n) + ")");
  }
  q_d_.setZero(n);
  v_d_.setZero(n);
  a_d_.setZero(n);
}

void JointVelocityTracking::configure(const core::ModelTerms& model) {
  joints_ = JointSet::resolve(model, p_.joints, "joint_velocity_tracking");
}

std::vector<core::SignalSpec> JointVelocityTracking::signals() const {
  std::vector<core::SignalSpec> s;
  for (size_t j = 0; j < joints_.names.size(); ++j) s.push_back({joints_.names[j] + "_d", joints_.units[j], "desired position"});
  for (size_t j = 0; j < joints_.names.size(); ++j) {
    s.push_back({joints_.names[j] + "_dot_d", joints_.units[j] + "/s", "desired velocity"});
  }
  for (size_t j = 0; j < joints_.names.size(); ++j) {
    s.push_back({joints_.names[j] + "_ddot_d", joints_.units[j] + "/s^2", "desired acceleration"});
  }
  return s;
}

void JointVelocityTracking::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  p_.reference->evaluate(obs.t, q_d_, v_d_, a_d_);
  const Eigen::Index n = q_d_.size();
  out.command.value.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    out.command.value[joints_.dofs[j]] = v_d_[j] + p_.k[j] * (q_d_[j] - obs.q[joints_.qpos[j]]);
    out.signals[j] = q_d_[j];
    out.signals[n + j] = v_d_[j];
    out.signals[2 * n + j] = a_d_[j];
  }
}

}  // namespace robosim::controllers
