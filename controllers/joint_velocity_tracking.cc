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
  qd_.setZero(n);
  qdd_.setZero(n);
  qddd_.setZero(n);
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
  p_.reference->evaluate(obs.t, qd_, qdd_, qddd_);
  const Eigen::Index n = qd_.size();
  out.command.value.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    out.command.value[joints_.dofs[j]] = qdd_[j] + p_.k[j] * (qd_[j] - obs.q[joints_.qpos[j]]);
    out.signals[j] = qd_[j];
    out.signals[n + j] = qdd_[j];
    out.signals[2 * n + j] = qddd_[j];
  }
}

}  // namespace robosim::controllers
