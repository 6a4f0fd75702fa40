#include "controllers/pid.h"

#include "controllers/gains.h"
#include "core/errors.h"

namespace robosim::controllers {

Pid::Pid(PidParams params) : p_(std::move(params)) {
  const auto n = static_cast<Eigen::Index>(p_.joints.size());
  if (n == 0) throw core::ConfigError("pid: no joints");
  requireGain("pid", "kp", p_.kp, n);
  requireGain("pid", "kd", p_.kd, n);
  requireGain("pid", "ki", p_.ki, n);
  if (!p_.reference) throw core::ConfigError("pid: no reference");
  if (p_.reference->dim() != n) {
    throw core::ConfigError("pid: reference has dimension " + std::to_string(p_.reference->dim()) + ", expected " +
                            std::to_string(n) + " (one per joint)");
  }
  qd_.setZero(n);
  qdd_.setZero(n);
  qdd2_.setZero(n);
}

void Pid::configure(const core::ModelTerms& model) { joints_ = JointSet::resolve(model, p_.joints, "pid"); }

std::vector<core::SignalSpec> Pid::state() const {
  std::vector<core::SignalSpec> s;
  for (size_t j = 0; j < joints_.names.size(); ++j) {
    s.push_back({"z_" + joints_.names[j], joints_.units[j] + " s", "integral of the error"});
  }
  return s;
}

std::vector<core::SignalSpec> Pid::signals() const {
  std::vector<core::SignalSpec> s;
  for (size_t j = 0; j < joints_.names.size(); ++j) {
    s.push_back({"e_" + joints_.names[j], joints_.units[j], "error q_d - q"});
  }
  for (size_t j = 0; j < joints_.names.size(); ++j) {
    s.push_back({"u_i_" + joints_.names[j], joints_.units[j] == "m" ? "N" : "N m", "integral action KI z"});
  }
  return s;
}

void Pid::compute(const core::Observation& obs, const Eigen::VectorXd& z, core::ControllerOutput& out) {
  p_.reference->evaluate(obs.t, qd_, qdd_, qdd2_);
  const Eigen::Index n = qd_.size();
  out.command.value.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    const int dof = joints_.dofs[j];
    const double e = qd_[j] - obs.q[joints_.qpos[j]], ed = qdd_[j] - obs.qd[dof];
    const double ui = p_.ki[j] * z[j];
    out.command.value[dof] = p_.kp[j] * e + p_.kd[j] * ed + ui;
    out.state_dot[j] = e;
    out.signals[j] = e;
    out.signals[n + j] = ui;
  }
}

}  // namespace robosim::controllers
