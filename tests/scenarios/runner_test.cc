// The runner and the Run query API in-process, on a small scenario defined here: common
// parameters, bindings (both models, plant-only), trials and the log, derived columns, queries
// at a time, and the tolerance measured by reruns at dt/2 and dt/4.
#include "scenarios/runner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "controllers/registry.h"
#include "scenarios/catalog.h"
#include "core/joint_references.h"

namespace robosim::scenarios {
namespace {

using Eigen::VectorXd;

// What Tiny's plan read from the bound models; its evaluation reports the tolerance its reruns
// measured (a value and a note), since an assessment is const.
class TinyAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const TinyAssessment>&, const Setup& s) {
    s.requireJoints({{"theta", mjJNT_SLIDE}, {"drop", mjJNT_SLIDE}});
    plant_B = s.plant->body_mass[1];
    plant_M = s.plant->body_mass[2];
    controller_M = s.controller_model->body_mass[2];
    Plan p;
    p.task.joints = {"theta"};
    p.task.joint_reference = std::make_shared<core::ConstantReference>(VectorXd::Constant(1, 0.5));
    p.controller = {"pid"};
    p.controller.set("kp", 60.0).set("kd", 20.0).set("ki", 30.0);
    p.trials = static_cast<int>(s.params.number("trials"));
    p.actuated_joints = {"theta"};
    p.traced = {"B"};
    p.derived = {closedFormColumn("twice_t", "s", [](double t, int trial) { return 2 * t + 100 * trial; })};
    return p;
  }
  void evaluate(const Run& run, Report& r) const override {
    const auto theta_half = [](const Run& x) { return VectorXd::Constant(1, x.at(0.25)->operator[]("theta")); };
    const Run::Tolerance tol = run.tolerance(theta_half, 1e-12);
    r.value("theta_half", theta_half(run)[0]);
    r.value("theta_half_tol", tol.tol);
    r.note(tol.how);
  }
  Visuals visuals(const Run&) const override { return {}; }

  double plant_B = 0, plant_M = 0, controller_M = 0;
};

// The rigid mass-pulley under a PID, with a binding of each kind.
class Tiny final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"tiny", "test", "mass-pulley", "models/mass_pulley_rigid.xml", "plant", "a test scenario", 0.5, 1e-3, {0, 0}, {0, 0}};
  }
  std::vector<ParamSpec> params() const override {
    return {ParamSpec::number("B", 2, "kg", "driven mass").positive(), ParamSpec::number("M", 1, "kg", "hanging").positive(),
            ParamSpec::number("trials", 2, "", "trials")};
  }
  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::bodyMass("B", "B"), Binding::bodyMass("M", "M").plantOnly()};
  }
  Plan plan(const Setup& s) const override { return planWith<TinyAssessment>(s); }
};

std::unique_ptr<Scenario> makeTiny() { return std::make_unique<Tiny>(); }

// The runner's own plan's assessment (the reruns at dt/2, dt/4 plan assessments of their own).
const TinyAssessment& tinyAssessment(const Runner& runner) {
  return dynamic_cast<const TinyAssessment&>(*runner.plan().assessment);
}
// The tolerance Tiny's evaluation measured, and how.
double measuredTol(const Report& r) { return r.values().at("theta_half_tol").get<double>(); }
std::string measuredHow(const Report& r) { return r.notes().empty() ? "" : r.notes().back(); }

// A scenario that reads a column the log does not have (a typo): refused by prepare(), before
// anything runs, as a programming error naming the column and listing the log's columns.
class Misspelt final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"misspelt", "test", "mass-pulley", "models/mass_pulley_rigid.xml", "plant", "a test scenario", 0.5, 1e-3, {0, 0}, {0, 0}};
  }
  std::vector<ParamSpec> params() const override { return {}; }
  Plan plan(const Setup&) const override {
    Plan p;
    p.assessment = std::make_shared<Unevaluated>();
    p.task.joints = {"theta"};
    p.task.joint_reference = std::make_shared<core::ConstantReference>(VectorXd::Constant(1, 0.5));
    p.controller = {"pid"};
    p.actuated_joints = {"theta"};
    p.derived = {closedFormColumn("theta_cf", "m", [](double, int) { return 0.0; })};
    p.reads = {"theta", "theta_cf", "e_theta", "theta_dto"};  // the last one misspelt
    return p;
  }

 private:
  struct Unevaluated final : Assessment {
    void evaluate(const Run&, Report&) const override { ADD_FAILURE() << "evaluated a run that should not have started"; }
    Visuals visuals(const Run&) const override { return {}; }
  };
};

TEST(Runner, AMisspeltColumnIsRefusedBeforeTheRun) {
  Misspelt probe;
  Runner runner([] { return std::make_unique<Misspelt>(); }, makeParamSet(probe), 0.5, 1e-3);
  try {
    runner.prepare();
    FAIL() << "prepare() accepted a plan reading a column the log lacks";
  } catch (const sim::UnknownColumnError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'theta_dto'"), std::string::npos) << m;
    EXPECT_NE(m.find("theta_dot"), std::string::npos) << "lists the columns there are: " << m;
    EXPECT_EQ(m.find("'theta_cf'"), std::string::npos) << "a derived column is part of the schema: " << m;
  }
  EXPECT_EQ(runner.steps(), 0) << "nothing was simulated";
}

// An exercise whose checks read its own law's signals (grades_any_controller false, as Tiny's
// defaults) refuses another controller before anything runs, naming the exercises that grade any.
TEST(Runner, AnExerciseGradingOnlyItsOwnLawRefusesAnotherController) {
  Tiny probe;
  ControllerSelection other;
  other.name = "computed_torque";
  Runner runner(makeTiny, makeParamSet(probe), 0.5, 1e-3, 0, other);
  try {
    runner.prepare();
    FAIL() << "prepare() accepted another controller on an exercise that grades only its own";
  } catch (const ParamError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("still read its own law's signals (pid)"), std::string::npos) << m;
    EXPECT_NE(m.find("--controller works on: rp_task_frame_fl, mass_pulley_pid"), std::string::npos) << m;
  }
  EXPECT_EQ(runner.steps(), 0) << "nothing was simulated";
}

TEST(Runner, TrialsLogQueriesAndBindings) {
  Tiny probe;
  ParamSet p = makeParamSet(probe);
  p.setAssignment("B=3");
  p.setAssignment("M=1.5");
  p.setAssignment("controller_model=models/mass_pulley_rigid.xml");
  Runner runner(makeTiny, p, 0.5, 1e-3);
  runner.prepare();
  const TinyAssessment* sc = &tinyAssessment(runner);
  EXPECT_EQ(sc->plant_B, 3);
  EXPECT_EQ(sc->plant_M, 1.5);
  EXPECT_EQ(sc->controller_M, 1.0) << "a plant-only binding leaves the controller model as loaded";
  runner.simulate();
  const scenarios::Run& run = runner.run();
  ASSERT_TRUE(run.completed()) << run.failure();
  EXPECT_EQ(run.trials(), 2);
  EXPECT_EQ(run.log().rows(), 2u * 501u);
  for (const char* c : {"t", "trial", "theta", "drop", "theta_dot", "drop_dot", "u_theta", "e_theta", "u_i_theta",
                        "z_theta", "B_x", "B_y", "B_z", "twice_t"}) {
    EXPECT_TRUE(run.log().hasColumn(c)) << c;
  }
  EXPECT_FALSE(run.log().hasColumn("u_drop")) << "no command column for the passive dof";
  EXPECT_EQ(run.units().at("u_theta"), "N");
  EXPECT_EQ(run.units().at("z_theta"), "m s");
  const auto [b1, e1] = run.rowsOf(1);
  EXPECT_EQ(b1, 501u);
  EXPECT_EQ(e1, 1002u);
  EXPECT_EQ(run.first(1).trial(), 1);
  EXPECT_EQ(run.first(1).t(), 0.0);
  EXPECT_DOUBLE_EQ(run.lastOf(0).t(), 0.5);
  const auto row = run.at(0.25, 1);
  ASSERT_TRUE(row.has_value());
  EXPECT_DOUBLE_EQ((*row)["twice_t"], 0.5 + 100);
  EXPECT_FALSE(run.at(0.75).has_value()) << "beyond the trial";
  // Same start, same controller memory (a PID has none across trials): the trials are identical.
  EXPECT_EQ(run.lastOf(0)["theta"], run.lastOf(1)["theta"]);
  EXPECT_TRUE(run.exact());
  Report report;
  runner.evaluate(report);
  // RK4 with continuous control is measured too: its rerun at dt/2 agrees, nothing is widened
  // (the runner's own evaluation, not a rerun's).
  EXPECT_EQ(measuredTol(report), 1e-12) << measuredHow(report);
  EXPECT_NE(measuredHow(report).find("agrees"), std::string::npos) << measuredHow(report);
}

TEST(Runner, ToleranceOfAnEulerRunFromItsMeasuredOrder) {
  Tiny probe;
  ParamSet p = makeParamSet(probe);
  p.setAssignment("integrator=euler");
  p.setAssignment("trials=1");
  Runner runner(makeTiny, p, 0.5, 1e-3);
  runner.prepare();
  runner.simulate();
  Report report;
  runner.evaluate(report);
  EXPECT_GT(measuredTol(report), 1e-7) << "widened by the measured discretization error";
  EXPECT_NE(measuredHow(report).find("observed order 1."), std::string::npos) << measuredHow(report);
  ASSERT_NE(runner.run().refined(1), nullptr);
  EXPECT_DOUBLE_EQ(runner.run().refined(1)->settings().dt_s, 5e-4);
  EXPECT_EQ(runner.run().refined(1)->log().rows(), 1001u);
}

TEST(Runner, BadInputIsRefusedBeforeAnythingRuns) {
  Tiny probe;
  ParamSet p = makeParamSet(probe);
  p.setAssignment("model=models/polar2r.xml");
  Runner runner(makeTiny, p, 0.5, 1e-3);
  try {
    runner.prepare();
    FAIL();
  } catch (const core::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no body 'B'"), std::string::npos) << e.what();
  }
}

// A static scenario (pure kinematics): no controller, no rollout, one logged row at q0.
class Still final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"still", "test", "mass-pulley", "models/mass_pulley_rigid.xml", "plant", "a static scenario", 1, 1e-3, {0.2, 0.2}, {0, 0}};
  }
  std::vector<ParamSpec> params() const override { return {}; }
  Plan plan(const Setup&) const override {
    Plan p;
    p.assessment = std::make_shared<AtQ0>();
    p.traced = {"B"};
    return p;
  }

 private:
  struct AtQ0 final : Assessment {
    void evaluate(const Run& run, Report& r) const override { r.check("B_x", 0.2, run.first()["B_x"], 1e-12, "q0"); }
    Visuals visuals(const Run&) const override { return {}; }
  };
};

TEST(Runner, StaticScenariosNeedNoRollout) {
  Still probe;
  Runner runner([] { return std::unique_ptr<Scenario>(new Still); }, makeParamSet(probe), 1, 1e-3);
  runner.prepare();
  runner.simulate();
  EXPECT_EQ(runner.run().log().rows(), 1u);
  Report report;
  runner.evaluate(report);
  EXPECT_EQ(report.passed(), 1);
  EXPECT_EQ(runner.controllerName(), "none");
}

// A scenario is const and keeps nothing between runs: planning it again (other values, the reruns at
// dt/2 and dt/4 included) leaves an earlier plan's assessment, and so its values and checks, as they were.
TEST(Runner, OneConstScenarioPlansEachRunAfresh) {
  const std::shared_ptr<const Scenario> rp = findScenario("rp_task_frame_fl").make();
  ParamSet first = makeParamSet(*rp), second = makeParamSet(*rp);
  first.setAssignment("T=2");
  second.setAssignment("T=2.5");
  Runner a(rp, first, 3, 1e-3), b(rp, second, 3, 1e-3);
  a.prepare();
  a.simulate();
  Report before;
  a.evaluate(before);
  b.prepare();  // the same scenario object, planned again with another motion time
  b.simulate();
  Report again, other;
  a.evaluate(again);
  b.evaluate(other);
  const auto json = [](const Report& r) {
    nlohmann::json j = {{"values", r.values()}, {"checks", nlohmann::json::array()}};
    for (const Check& c : r.checks()) j["checks"].push_back(c.toJson());
    return j;
  };
  EXPECT_EQ(json(before), json(again));
  EXPECT_EQ(before.failed(), 0) << json(before).dump(1);
  EXPECT_EQ(other.failed(), 0) << json(other).dump(1);
  EXPECT_NE(a.plan().assessment, b.plan().assessment);
  // Ts = T - L/V with L = |Pf - Pi| = 5 m, V = 3 m/s: each run's own T.
  EXPECT_NEAR(before.values().at("Ts").get<double>(), 2 - 5.0 / 3, 1e-12);
  EXPECT_NEAR(other.values().at("Ts").get<double>(), 2.5 - 5.0 / 3, 1e-12);
}

TEST(Report, CountsAndJson) {
  Report r;
  r.check("a", 1.0, 1.0, 0, "exact");
  r.check("b", Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 2.5), 0.1, "off");
  r.skip("c", "too short");
  r.notApplicable("d", "variant");
  EXPECT_EQ(r.passed(), 1);
  EXPECT_EQ(r.failed(), 1);
  EXPECT_EQ(r.skipped(), 2);
  EXPECT_EQ(r.requiredSkipped(), 1);
  const auto j = r.checks()[2].toJson();
  EXPECT_TRUE(j["pass"].is_null());
  EXPECT_EQ(j["reason"], "too short");
  EXPECT_TRUE(j["required"].get<bool>());
  EXPECT_EQ(r.checks()[1].toJson()["error"], 0.5);
  r.value("nan", NAN);
  EXPECT_TRUE(r.values()["nan"].is_null());
}

}  // namespace
}  // namespace robosim::scenarios
