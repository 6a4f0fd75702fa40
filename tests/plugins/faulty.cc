// A plug-in that misbehaves on purpose, in the way its `fault` parameter says, around a plain PD
// on the first joint of the exercise's joint reference (which regulates the mass-pulley well enough):
//   make, make_int          the factory throws a std::runtime_error / an int
//   configure, reset        configure() / reset() throws
//   compute, compute_int    compute() throws a std::logic_error / a const char*, at t >= 0.1 s
//   end_trial               endTrial() throws
//   nan_command, nan_state  compute() writes NaN into the command / the state derivative at t >= 0.1 s
//   resize_command          compute() assigns a command of another size
//   allocate                compute() allocates on the heap at every call (reported, not refused)
//   hang, hang_configure    compute() at t >= 0.1 s / configure() never returns (an endless loop that
//                           no signal interrupts: what the binary's watchdog ends)
//   exit, exit_configure    compute() at t >= 0.1 s / configure() calls exit(0)
// and `kind` = velocity declares joint-velocity commands (the mass-pulley takes forces).
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/plugin.h"

namespace {

using Eigen::VectorXd;

class Faulty : public robosim::core::Controller {
 public:
  Faulty(const robosim::core::Task& task, std::string fault, bool velocity)
      : task_(task), fault_(std::move(fault)), velocity_(velocity) {
    n_ = task.joint_reference ? task.joint_reference->dim() : 0;
    qd_.setZero(n_), vd_.setZero(n_), ad_.setZero(n_);
  }
  std::string name() const override { return "faulty"; }
  robosim::core::CommandKind commandKind() const override {
    return velocity_ ? robosim::core::CommandKind::kJointVelocity : robosim::core::CommandKind::kTorque;
  }
  void configure(const robosim::core::ModelTerms& model) override {
    if (fault_ == "configure") throw std::runtime_error("configure() refuses this model on purpose");
    if (fault_ == "hang_configure") spinForever();
    if (fault_ == "exit_configure") std::exit(0);
    dof_ = model.dofOfJoint(task_.joints.at(0));
  }
  std::vector<robosim::core::SignalSpec> state() const override { return {{"z", "m s", "integral of the error"}}; }
  void reset(const robosim::core::Observation&, Eigen::Ref<VectorXd> x0) override {
    if (fault_ == "reset") throw std::out_of_range("reset() fails on purpose");
    x0.setZero();
  }
  void compute(const robosim::core::Observation& obs, const VectorXd& x, robosim::core::ControllerOutput& out) override {
    task_.joint_reference->evaluate(obs.t, qd_, vd_, ad_);
    const double e = qd_[0] - obs.q[dof_];
    out.command.value.setZero();
    out.command.value[dof_] = 60 * e - 20 * obs.qd[dof_] + 30 * x[0];
    out.state_dot[0] = e;
    const bool late = obs.t >= 0.1;
    if (late && fault_ == "compute") throw std::logic_error("compute() fails on purpose at t >= 0.1 s");
    if (late && fault_ == "compute_int") throw "a C string, not an exception";
    if (late && fault_ == "hang") spinForever();
    if (late && fault_ == "exit") std::exit(0);
    if (late && fault_ == "nan_command") out.command.value[dof_] = std::numeric_limits<double>::quiet_NaN();
    if (late && fault_ == "nan_state") out.state_dot[0] = std::numeric_limits<double>::quiet_NaN();
    if (fault_ == "resize_command") out.command.value = VectorXd::Zero(out.command.value.size() + 1);
    // One heap allocation per call, kept in a member so that the compiler cannot elide it.
    if (fault_ == "allocate") scratch_.reset(new double[16]{e});
  }
  // Busy for ever; the volatile counter keeps the loop from being optimised away.
  static void spinForever() {
    for (volatile unsigned long spins = 0;; spins = spins + 1) {
    }
  }
  void endTrial(const robosim::core::Observation&, const VectorXd&) override {
    if (fault_ == "end_trial") throw std::runtime_error("endTrial() fails on purpose");
  }

 private:
  robosim::core::Task task_;
  std::string fault_;
  bool velocity_;
  long n_ = 0;
  int dof_ = 0;
  VectorXd qd_, vd_, ad_;
  std::unique_ptr<double[]> scratch_;
};

robosim::core::ControllerPlugin describe() {
  using robosim::core::ParamSpec;
  return {"faulty", "0.0.1", "fails in the way its fault parameter says",
          {ParamSpec::choice("fault", "none",
                             {"none", "make", "make_int", "configure", "reset", "compute", "compute_int", "end_trial",
                              "nan_command", "nan_state", "resize_command", "allocate", "hang", "hang_configure", "exit", "exit_configure"},
                             "the failure to inject"),
           ParamSpec::choice("kind", "torque", {"torque", "velocity"}, "the command kind it declares")},
          [](const robosim::core::Task& task, const robosim::core::ParamSet& p) -> std::unique_ptr<robosim::core::Controller> {
            const std::string fault = p.text("fault");
            if (fault == "make") throw std::runtime_error("the factory fails on purpose");
            if (fault == "make_int") throw 42;
            if (!task.joint_reference) throw robosim::core::ConfigError("faulty needs a joint reference");
            return std::make_unique<Faulty>(task, fault, p.text("kind") == "velocity");
          }};
}

}  // namespace

ROBOSIM_CONTROLLER_PLUGIN(describe)
