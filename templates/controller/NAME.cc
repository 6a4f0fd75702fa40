#include "@NAME@.h"

#include "core/errors.h"

namespace @NAME@ {

using robosim::core::ConfigError;
using robosim::core::ParamSet;
using robosim::core::ParamSpec;

@CLASS@::@CLASS@(const robosim::core::Task& task, Eigen::VectorXd kp, Eigen::VectorXd kd, Eigen::VectorXd ki)
    : task_(task), kp_(std::move(kp)), kd_(std::move(kd)), ki_(std::move(ki)) {
  const long n = task_.joint_reference->dim();
  q_d_.setZero(n);
  qd_d_.setZero(n);
  qdd_d_.setZero(n);
}

void @CLASS@::configure(const robosim::core::ModelTerms& model) {
  dofs_.clear();
  units_.clear();
  for (const std::string& joint : task_.joints) {
    dofs_.push_back(model.dofOfJoint(joint));  // throws ConfigError for a joint the model lacks
    units_.push_back(model.dofUnit(dofs_.back()));
    if (!model.actuated()[dofs_.back()]) throw ConfigError("@NAME@: joint '" + joint + "' is not actuated");
  }
}

std::vector<robosim::core::SignalSpec> @CLASS@::state() const {
  std::vector<robosim::core::SignalSpec> s;
  for (size_t j = 0; j < task_.joints.size(); ++j) {
    s.push_back({"z_" + task_.joints[j], (j < units_.size() ? units_[j] : "") + " s", "integral of the error"});
  }
  return s;
}

// Logged as columns. u_i_<joint> is what the checks of an exercise's own PID read (mass_pulley_pid's
// steady state, its plot of KI z) when this law declares implements = "pid": keep the name.
std::vector<robosim::core::SignalSpec> @CLASS@::signals() const {
  std::vector<robosim::core::SignalSpec> s;
  for (size_t j = 0; j < task_.joints.size(); ++j) {
    s.push_back({"e_" + task_.joints[j], j < units_.size() ? units_[j] : "", "error q_d - q"});
  }
  for (size_t j = 0; j < task_.joints.size(); ++j) {
    const bool linear = j < units_.size() && units_[j] == "m";
    s.push_back({"u_i_" + task_.joints[j], linear ? "N" : "N m", "integral action KI z"});
  }
  return s;
}

// The integral starts at 0 in every trial.
void @CLASS@::reset(const robosim::core::Observation&, Eigen::Ref<Eigen::VectorXd> z0) { z0.setZero(); }

void @CLASS@::compute(const robosim::core::Observation& obs, const Eigen::VectorXd& z, robosim::core::ControllerOutput& out) {
  task_.joint_reference->evaluate(obs.t, q_d_, qd_d_, qdd_d_);
  out.command.value.setZero();  // 0 on every dof this law does not drive
  for (size_t j = 0; j < dofs_.size(); ++j) {
    const int i = dofs_[j];
    const double e = q_d_[j] - obs.q[i], e_dot = qd_d_[j] - obs.qd[i];
    out.command.value[i] = kp_[j] * e + kd_[j] * e_dot + ki_[j] * z[j];
    out.state_dot[j] = e;  // z' = e
    out.signals[j] = e;
    out.signals[dofs_.size() + j] = ki_[j] * z[j];
  }
}

void @CLASS@::endTrial(const robosim::core::Observation&, const Eigen::VectorXd&) {}

namespace {

// A per-joint gain: one value for every joint, or one per joint.
Eigen::VectorXd perJoint(const ParamSet& p, const std::string& key, long n) {
  const Eigen::VectorXd v = p.vector(key);
  if (v.size() == 1) return Eigen::VectorXd::Constant(n, v[0]);
  if (v.size() != n) throw ConfigError("@NAME@: '" + key + "' has " + std::to_string(v.size()) + " values, the task " + std::to_string(n) + " joints");
  return v;
}

}  // namespace

robosim::core::ControllerPlugin describe() {
  robosim::core::ControllerPlugin p;
  p.name = "@NAME@";
  p.version = "0.1";
  p.description = "joint PID with the integral as state (a template: make it your law)";
  p.params = {ParamSpec::vector("kp", {100}, "N/m | N m/rad", "proportional gain per joint").anySize(),
              ParamSpec::vector("kd", {20}, "N s/m | N m s/rad", "derivative gain per joint").anySize(),
              ParamSpec::vector("ki", {50}, "N/(m s) | N m/(rad s)", "integral gain per joint").anySize()};
  p.make = [](const robosim::core::Task& task, const ParamSet& params) -> std::unique_ptr<robosim::core::Controller> {
    if (!task.joint_reference) throw ConfigError("@NAME@ needs an exercise with a joint reference (q_d)");
    const long n = static_cast<long>(task.joints.size());
    return std::make_unique<@CLASS@>(task, perJoint(params, "kp", n), perJoint(params, "kd", n), perJoint(params, "ki", n));
  };
  // p.implements = "pid";  // to be graded as an exercise's own law instead (core/plugin.h)
  return p;
}

}  // namespace @NAME@

ROBOSIM_CONTROLLER_PLUGIN(@NAME@::describe)
