// The refiner: the reruns at dt / 2^level that size a check's tolerance, planned again from the same
// const scenario, parameters and controller selection, with nothing of the Runner that made the run.
#include "scenarios/refiner.h"

#include <gtest/gtest.h>

#include "scenarios/catalog.h"

namespace robosim::scenarios {
namespace {

std::shared_ptr<const Scenario> pid() { return std::shared_ptr<const Scenario>(findScenario("mass_pulley_pid").make()); }

std::shared_ptr<const ParamSet> params(const Scenario& s, const std::string& assignment) {
  auto p = std::make_shared<ParamSet>(makeParamSet(s));
  p->setAssignment(assignment);
  return p;
}

TEST(Refiner, RerunsTheSameRunAtAFinerStepOnItsOwn) {
  const auto scenario = pid();
  std::unique_ptr<scenarios::Run> fine;
  {
    // The refiner outlives the Runner-free copies it was given: it holds its own.
    Refiner refiner(scenario, params(*scenario, "KP=70"), 0.2, 1e-3, 0, {}, 1, 1e7);
    fine = refiner.rerun(1);
  }
  ASSERT_NE(fine, nullptr);
  EXPECT_TRUE(fine->completed());
  EXPECT_DOUBLE_EQ(fine->settings().dt_s, 0.5e-3) << "dt / 2";
  EXPECT_EQ(fine->params().number("KP"), 70) << "the run's own parameters";
  EXPECT_NEAR(fine->last().t(), 0.2, 1e-12) << "the same duration";
  EXPECT_EQ(fine->refined(1), nullptr) << "a rerun is not refined again";

  // The same as the run itself at that step: a Runner at dt / 2 gives the same log.
  Runner direct(scenario, *params(*scenario, "KP=70"), 0.2, 0.5e-3);
  direct.prepare();
  direct.simulate();
  EXPECT_EQ(direct.run().series("theta"), fine->series("theta"));
}

TEST(Refiner, ARerunBeyondTheStepLimitIsNotMade) {
  const auto scenario = pid();
  const Refiner refiner(scenario, params(*scenario, "KP=70"), 1.0, 1e-3, 0, {}, 1, 3000);
  EXPECT_NE(refiner.rerun(1), nullptr) << "2000 steps";
  EXPECT_EQ(refiner.rerun(2), nullptr) << "4000 steps are over the limit of 3000";
}

TEST(Refiner, AStopRequestStopsTheRerun) {
  const auto scenario = pid();
  Refiner refiner(scenario, params(*scenario, "KP=70"), 0.2, 1e-3, 0, {}, 1, 1e7);
  refiner.setStopRequest([] { return true; }, [] { return std::string("stopped by the test"); });
  EXPECT_THROW(refiner.rerun(1), StopRequested);
}

}  // namespace
}  // namespace robosim::scenarios
