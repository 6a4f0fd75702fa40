// An exercise plug-in (scenarios/exercise_plugin.h) as a teacher would write one: a ball on a vertical
// slide released from rest with no force on it (a zero-gain PID: f = 0), so z(t) = z0 - g0 t^2 / 2.
// Its model, models/drop.xml, lies beside the library. One check compares the plant's z at the end
// with the closed form; a second value, z_mid, is what a sweep reads. exercise_drop_misspelt_read.cc
// is the same exercise with a misspelt declared read (refused before the run, exit 2).
#include <cmath>
#include <memory>

#include "core/joint_references.h"
#include "scenarios/exercise_plugin.h"
#include "scenarios/scenario.h"

#ifndef DROP_NAME
#define DROP_NAME exercise_drop
#define DROP_CF_READ "z_cf"
#endif
#define DROP_TEXT2(x) #x
#define DROP_TEXT(x) DROP_TEXT2(x)

namespace {

using namespace robosim::scenarios;

class DropAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const DropAssessment>& self, const Setup& s) {
    s.requireJoints({{"z", mjJNT_SLIDE}});
    g0_ = s.params.number("g0");
    z0_ = s.params.vector("q0")[0];
    Plan plan;
    plan.task.joints = {"z"};
    plan.task.joint_reference = std::make_shared<robosim::core::ConstantReference>(Eigen::VectorXd::Constant(1, z0_));
    plan.controller = {"pid"};
    plan.controller.set("kp", 0.0).set("kd", 0.0).set("ki", 0.0);
    plan.traced = {"ball"};
    plan.derived = {closedFormColumn("z_cf", "m", [self](double t, int) { return self->z(t); })};
    plan.reads = {"z", DROP_CF_READ};
    return plan;
  }

  double z(double t) const { return z0_ - g0_ * t * t / 2; }

  void evaluate(const Run& run, Report& r) const override {
    const Row end = run.last();
    r.value("z_end", end["z"]);
    r.value("drop_time_cf", std::sqrt(2 * (z0_ + 1) / std::max(g0_, 1e-12)));  // to the floor at z = -1 m
    r.check("z_end", z(end.t()), end["z"], 1e-9 * (1 + std::abs(z(end.t()))),
            "z0 - g0 t^2 / 2: m z'' = -m g0 with no force on the ball");
  }

  Visuals visuals(const Run&) const override {
    Visuals v;
    v.view = View::kFront;
    v.keep_in_view = {"ball"};
    v.hud = {{"z [m]", "z"}};
    v.plots = {{"z.png", "z: simulated and closed form", "z [m]",
                {{"z", "z", kMeasured, 0}, {"closed form", "z_cf", kClosedForm, 2}}}};
    return v;
  }

 private:
  double g0_ = 0, z0_ = 0;
};

class Drop final : public Scenario {
 public:
  ScenarioInfo info() const override {
    ScenarioInfo i;
    i.name = DROP_TEXT(DROP_NAME);
    i.seed = "a test's own";
    i.robot = "a ball on a vertical slide";
    i.model = "models/drop.xml";  // beside the library
    i.description = "A ball released from rest: z(t) = z0 - g0 t^2 / 2.";
    i.duration_s = 0.4;
    i.q0 = {0};
    i.qd0 = {0};
    i.grades_any_controller = true;  // the check reads only the plant
    return i;
  }
  std::vector<ParamSpec> params() const override {
    return {ParamSpec::number("g0", 9.81, "m/s^2", "gravity").nonNegative()};
  }
  std::vector<Binding> bindings(const ParamSet&) const override { return {Binding::gravity("g0")}; }
  Plan plan(const Setup& s) const override { return planWith<DropAssessment>(s); }
};

std::unique_ptr<Scenario> makeDrop() { return std::make_unique<Drop>(); }

}  // namespace

ROBOSIM_EXERCISE_PLUGIN(DROP_NAME, makeDrop)
