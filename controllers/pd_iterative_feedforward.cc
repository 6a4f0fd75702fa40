#include "controllers/pd_iterative_feedforward.h"

#include "controllers/gains.h"
#include "core/errors.h"

namespace robosim::controllers {

PdIterativeFeedforward::PdIterativeFeedforward(PdIterativeFeedforwardParams params) : p_(std::move(params)) {
  const char* who = "pd_iterative_feedforward";
  const auto n = static_cast<Eigen::Index>(p_.joints.size());
  if (n == 0) throw core::ConfigError(std::string(who) + ": no joints");
  requireGain(who, "kp", p_.kp, n);
  requireGain(who, "kd", p_.kd, n);
  if (p_.learning_gain.size() == 0) p_.learning_gain = p_.kp;
  requireGain(who, "learning_gain", p_.learning_gain, n);
  if (p_.v0.size() == 0) p_.v0 = Eigen::VectorXd::Zero(n);
  requireGain(who, "v0", p_.v0, n);
  if (!p_.reference) throw core::ConfigError(std::string(who) + ": no reference");
  if (p_.reference->dim() != n) {
    throw core::ConfigError(std::string(who) + ": reference has dimension " + std::to_string(p_.reference->dim()) +
                            ", expected " + std::to_string(n) + " (one per joint)");
  }
  qd_.setZero(n);
  qdd_.setZero(n);
  qdd2_.setZero(n);
}

void PdIterativeFeedforward::configure(const core::ModelTerms& model) {
  joints_ = JointSet::resolve(model, p_.joints, "pd_iterative_feedforward");
}

std::vector<core::SignalSpec> PdIterativeFeedforward::signals() const {
  std::vector<core::SignalSpec> s;
  for (size_t j = 0; j < joints_.names.size(); ++j) s.push_back({"e_" + joints_.names[j], joints_.units[j], "error q_d - q"});
  return s;
}

std::vector<core::SignalSpec> PdIterativeFeedforward::memory() const {
  std::vector<core::SignalSpec> s;
  for (size_t j = 0; j < joints_.names.size(); ++j) {
    s.push_back({"v_" + joints_.names[j], joints_.units[j] == "m" ? "N" : "N m", "feedforward of this trial, learned from the earlier ones"});
  }
  return s;
}

void PdIterativeFeedforward::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  p_.reference->evaluate(obs.t, qd_, qdd_, qdd2_);
  const Eigen::Index n = qd_.size();
  out.command.value.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double e = qd_[j] - obs.q[joints_.qpos[j]], ed = qdd_[j] - obs.qd[joints_.dofs[j]];
    out.command.value[joints_.dofs[j]] = p_.kp[j] * e + p_.kd[j] * ed + (*obs.memory)[j];
    out.signals[j] = e;
  }
}

void PdIterativeFeedforward::updateMemory(const core::Observation& last, const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd> v) {
  p_.reference->evaluate(last.t, qd_, qdd_, qdd2_);
  for (Eigen::Index j = 0; j < v.size(); ++j) v[j] += p_.learning_gain[j] * (qd_[j] - last.q[joints_.qpos[j]]);
}

}  // namespace robosim::controllers
