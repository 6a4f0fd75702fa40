// @NAME@: the mass-pulley of robosim's models/mass_pulley_rigid.xml released from rest with no force
// on it (a zero-gain PID: F = 0), so that the hanging mass M pulls the table's mass B:
//   (B + M) theta'' = M g0   =>   theta(t) = theta0 + M g0 t^2 / (2 (B + M)).
// One check compares the plant's theta at the end with that closed form. Change the model, the
// parameters, the plan and the checks to your exercise.
#include <memory>

#include "core/joint_references.h"
#include "scenarios/exercise_plugin.h"
#include "scenarios/scenario.h"

namespace {

using namespace robosim::scenarios;

// What one plan() read from the parameters, and the checks and pictures computed from it.
class @CLASS@Assessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const @CLASS@Assessment>& self, const Setup& s) {
    s.requireJoints({{"theta", mjJNT_SLIDE}, {"drop", mjJNT_SLIDE}});
    B_ = s.params.number("B");
    M_ = s.params.number("M");
    g0_ = s.params.number("g0");
    theta0_ = s.params.vector("q0")[0];
    Plan plan;
    // The task: regulate theta (to its start; the zero gains make F = 0 whatever it says).
    plan.task.joints = {"theta"};
    plan.task.joint_reference = std::make_shared<robosim::core::ConstantReference>(Eigen::VectorXd::Constant(1, theta0_));
    plan.controller = {"pid"};
    plan.controller.set("kp", 0.0).set("kd", 0.0).set("ki", 0.0);
    plan.actuated_joints = {"theta"};
    plan.traced = {"B", "M"};
    plan.derived = {closedFormColumn("theta_cf", "m", [self](double t, int) { return self->theta(t); })};
    plan.reads = {"theta", "theta_cf"};
    return plan;
  }

  double theta(double t) const { return theta0_ + M_ * g0_ * t * t / (2 * (B_ + M_)); }

  void evaluate(const Run& run, Report& r) const override {
    const Row end = run.last();
    r.value("theta_end", end["theta"]);
    // The rigid cable is a stiff equality: the motion is rigid to about 1e-4 of the gap.
    r.check("theta_end", theta(end.t()), end["theta"], 1e-3 * (1 + std::abs(theta(end.t()))),
            "theta0 + M g0 t^2 / (2 (B + M)): (B + M) theta'' = M g0 with no force on B");
  }

  Visuals visuals(const Run&) const override {
    Visuals v;
    v.view = View::kFront;
    v.keep_in_view = {"B", "M"};
    v.hud = {{"theta [m]", "theta"}};
    v.plots = {{"theta.png", "theta: simulated and closed form", "theta [m]",
                {{"theta", "theta", kMeasured, 0}, {"closed form", "theta_cf", kClosedForm, 2}}}};
    return v;
  }

 private:
  double B_ = 0, M_ = 0, g0_ = 0, theta0_ = 0;
};

class @CLASS@ final : public Scenario {
 public:
  ScenarioInfo info() const override {
    ScenarioInfo i;
    i.name = "@NAME@";
    i.seed = "your own";
    i.robot = "mass-pulley, rigid cable";
    i.model = "models/mass_pulley_rigid.xml";  // found among robosim's installed models
    i.description = "The mass-pulley released from rest with no force on B: theta(t) = theta0 + M g0 t^2 / (2 (B + M)).";
    i.duration_s = 0.5;
    i.q0 = {0, 0};
    i.qd0 = {0, 0};
    i.grades_any_controller = true;  // the check reads only the plant
    return i;
  }
  std::vector<ParamSpec> params() const override {
    return {ParamSpec::number("B", 2, "kg", "mass on the table").positive(),
            ParamSpec::number("M", 1, "kg", "hanging mass").positive(),
            ParamSpec::number("g0", 9.81, "m/s^2", "gravity").nonNegative()};
  }
  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::bodyMass("B", "B"), Binding::bodyMass("M", "M"), Binding::gravity("g0")};
  }
  Plan plan(const Setup& s) const override { return planWith<@CLASS@Assessment>(s); }
};

std::unique_ptr<Scenario> make@CLASS@() { return std::make_unique<@CLASS@>(); }

}  // namespace

// The exercise as a plug-in that every door runs by its path (build/lib@NAME@.so: robosim, robosim-sweep,
// robosim.run); @NAME@_main.cc makes the same compiled exercise a program of its own (build/@NAME@).
ROBOSIM_EXERCISE_PLUGIN(@NAME@, make@CLASS@)
