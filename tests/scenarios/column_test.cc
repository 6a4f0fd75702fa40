// Typed column handles (scenarios/column.h): declared by Plan::read, resolved by the runner before the
// first step, read by position; a misspelt one refused before anything runs.
#include "scenarios/column.h"

#include <gtest/gtest.h>

#include "core/joint_references.h"
#include "scenarios/runner.h"

namespace robosim::scenarios {
namespace {

using Eigen::VectorXd;

// The mass-pulley under the PID for a short while; its assessment reads theta, a derived column and
// a controller signal through handles, and `misread` through one whose name is misspelt.
class HandleAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const HandleAssessment>&, const Setup& s) {
    Plan p;
    p.task.joints = {"theta"};
    p.task.joint_reference = std::make_shared<core::ConstantReference>(VectorXd::Constant(1, 0.5));
    p.controller = {"pid"};
    p.actuated_joints = {"theta"};
    p.derived = {closedFormColumn("twice_t", "s", [](double t, int) { return 2 * t; })};
    theta = p.read("theta");
    twice_t = p.read("twice_t");
    error = p.read(s.params.text("misread") == "yes" ? "e_thetta" : "e_theta");
    return p;
  }
  void evaluate(const Run& run, Report& r) const override {
    r.value("theta_by_handle", run.last()[theta]);
    r.value("theta_by_name", run.last()["theta"]);
    r.value("series_equal", run.series(theta) == run.series("theta") && run.series(twice_t) == run.series("twice_t") &&
                                run.series(error, 0) == run.series("e_theta", 0));
  }
  Visuals visuals(const Run&) const override { return {}; }
  Column theta, twice_t, error;
};

class Handles final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"handles", "test", "mass-pulley", "models/mass_pulley_rigid.xml", "plant", "a test scenario", 0.2, 1e-3, {0, 0}, {0, 0}};
  }
  std::vector<ParamSpec> params() const override { return {ParamSpec::text("misread", "no", "misspell a read")}; }
  Plan plan(const Setup& s) const override { return planWith<HandleAssessment>(s); }
};

TEST(Column, IsUnresolvedUntilTheRunnerResolvesThePlan) {
  Plan p;
  const Column c = p.read("theta");
  EXPECT_EQ(c.name(), "theta");
  EXPECT_EQ(p.reads.back(), "theta") << "a handle's read is declared like any other";
  EXPECT_THROW(c.index(), std::logic_error);
  EXPECT_THROW(Column().name(), std::logic_error) << "a handle no plan declared";
}

TEST(Column, ReadsByPositionWhatTheNameReads) {
  Handles probe;
  Runner runner([] { return std::make_unique<Handles>(); }, makeParamSet(probe), 0.2, 1e-3);
  runner.prepare();
  for (const auto& h : runner.plan().read_handles) EXPECT_GE(h->index, 0) << h->name << " resolved before the first step";
  EXPECT_EQ(runner.steps(), 0);
  runner.simulate();
  Report report;
  runner.evaluate(report);
  EXPECT_EQ(report.values()["theta_by_handle"], report.values()["theta_by_name"]);
  EXPECT_EQ(report.values()["series_equal"], true);
}

TEST(Column, AMisspeltHandleIsRefusedBeforeTheRun) {
  Handles probe;
  ParamSet p = makeParamSet(probe);
  p.setAssignment("misread=yes");
  Runner runner([] { return std::make_unique<Handles>(); }, p, 0.2, 1e-3);
  try {
    runner.prepare();
    FAIL() << "prepare() accepted a handle of a column the log lacks";
  } catch (const sim::UnknownColumnError& e) {
    EXPECT_NE(std::string(e.what()).find("'e_thetta'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(runner.steps(), 0) << "nothing was simulated";
}

}  // namespace
}  // namespace robosim::scenarios
