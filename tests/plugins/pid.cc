// A joint PID (seed 000 ex. 3), written from the exercise's text against the installed headers only:
//   F = KP e - KD q' + KI z,  z' = e,  e = q_d - q   (the derivative on the measurement: q_d is constant),
// publishing what robosim's pid publishes (e_<joint>, u_i_<joint> = KI z) so that it is graded as
// the exercise's law ("implements": "pid").
// WRONG_HALF_KD: the derivative gain halved (KD/2 where KD is written).
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/plugin.h"

namespace {

using Eigen::VectorXd;

class MyPid : public robosim::core::Controller {
 public:
  MyPid(const robosim::core::Task& task, VectorXd kp, VectorXd kd, VectorXd ki)
      : task_(task), kp_(std::move(kp)), kd_(std::move(kd)), ki_(std::move(ki)) {
    const long n = static_cast<long>(task.joints.size());
    qd_.setZero(n), vd_.setZero(n), ad_.setZero(n);
  }
  std::string name() const override { return "my_pid"; }
  robosim::core::CommandKind commandKind() const override { return robosim::core::CommandKind::kTorque; }
  void configure(const robosim::core::ModelTerms& model) override {
    dof_.clear();
    units_.clear();
    for (const std::string& j : task_.joints) {
      dof_.push_back(model.dofOfJoint(j));  // throws ConfigError for a joint the model lacks
      units_.push_back(model.dofUnit(dof_.back()));
    }
  }
  std::vector<robosim::core::SignalSpec> state() const override {
    std::vector<robosim::core::SignalSpec> s;
    for (size_t j = 0; j < task_.joints.size(); ++j) s.push_back({"z_" + task_.joints[j], unit(j) + " s", "integral of the error"});
    return s;
  }
  std::vector<robosim::core::SignalSpec> signals() const override {
    std::vector<robosim::core::SignalSpec> s;
    for (size_t j = 0; j < task_.joints.size(); ++j) s.push_back({"e_" + task_.joints[j], unit(j), "error q_d - q"});
    for (size_t j = 0; j < task_.joints.size(); ++j) {
      s.push_back({"u_i_" + task_.joints[j], unit(j) == "m" ? "N" : "N m", "integral action KI z"});
    }
    return s;
  }
  void reset(const robosim::core::Observation&, Eigen::Ref<VectorXd> z0) override { z0.setZero(); }
  void compute(const robosim::core::Observation& obs, const VectorXd& z, robosim::core::ControllerOutput& out) override {
    task_.joint_reference->evaluate(obs.t, qd_, vd_, ad_);
    out.command.value.setZero();
    const long n = static_cast<long>(dof_.size());
    for (long j = 0; j < n; ++j) {
      const int i = dof_[j];
      const double e = qd_[j] - obs.q[i];
#ifdef WRONG_HALF_KD
      const double kd = kd_[j] / 2;
#else
      const double kd = kd_[j];
#endif
      out.command.value[i] = kp_[j] * e - kd * obs.qd[i] + ki_[j] * z[j];
      out.state_dot[j] = e;
      out.signals[j] = e;
      out.signals[n + j] = ki_[j] * z[j];
    }
  }

 private:
  std::string unit(size_t j) const { return j < units_.size() ? units_[j] : "m"; }
  robosim::core::Task task_;
  VectorXd kp_, kd_, ki_;
  std::vector<int> dof_;
  std::vector<std::string> units_;
  VectorXd qd_, vd_, ad_;
};

VectorXd perJoint(const robosim::core::ParamSet& p, const std::string& key, long n) {
  const VectorXd v = p.vector(key);
  if (v.size() == 1) return VectorXd::Constant(n, v[0]);
  if (v.size() != n) throw robosim::core::ConfigError("my_pid: " + key + " needs 1 or " + std::to_string(n) + " values");
  return v;
}

robosim::core::ControllerPlugin describe() {
  using robosim::core::ParamSpec;
  return {"my_pid", "1.0", "a joint PID, re-implemented outside robosim",
          {ParamSpec::vector("kp", {60}, "N/m | N m/rad", "proportional gain per joint").anySize(),
           ParamSpec::vector("kd", {20}, "N s/m | N m s/rad", "derivative gain per joint").anySize(),
           ParamSpec::vector("ki", {30}, "N/(m s) | N m/(rad s)", "integral gain per joint").anySize()},
          [](const robosim::core::Task& task, const robosim::core::ParamSet& p) -> std::unique_ptr<robosim::core::Controller> {
            if (!task.joint_reference) throw robosim::core::ConfigError("my_pid needs a joint reference");
            const long n = static_cast<long>(task.joints.size());
            return std::make_unique<MyPid>(task, perJoint(p, "kp", n), perJoint(p, "kd", n), perJoint(p, "ki", n));
          },
          "pid"};
}

}  // namespace

ROBOSIM_CONTROLLER_PLUGIN(describe)
