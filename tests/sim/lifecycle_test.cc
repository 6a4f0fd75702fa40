// The controller lifecycle as the simulation drives it: configure once, then for every trial
// reset -> compute ... -> endTrial, with the continuous state set by reset at each trial's start.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/model_loader.h"
#include "sim/simulation.h"

namespace robosim::sim {
namespace {

using Vec = Eigen::VectorXd;

class Recording final : public core::Controller {
 public:
  std::string name() const override { return "recording"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  void configure(const core::ModelTerms&) override { calls.push_back("configure"); }
  std::vector<core::SignalSpec> state() const override { return {{"x", "", ""}}; }
  void reset(const core::Observation& first, Eigen::Ref<Vec> x0) override {
    calls.push_back("reset " + std::to_string(first.trial) + " t=" + std::to_string(first.t));
    x0[0] = 10 * (first.trial + 1);
  }
  void compute(const core::Observation& obs, const Vec& x, core::ControllerOutput& out) override {
    if (calls.back().rfind("compute", 0) != 0) calls.push_back("compute");
    if (obs.t == 0) start_states.push_back(x[0]);
    out.command.value[0] = 0;
    out.state_dot[0] = 1;
  }
  void endTrial(const core::Observation& last, const Vec& x) override {
    calls.push_back("endTrial " + std::to_string(last.trial) + " t=" + std::to_string(last.t) + " x=" +
                    std::to_string(x[0]));
  }
  std::vector<std::string> calls;
  std::vector<double> start_states;
};

TEST(Lifecycle, ConfigureOnceThenResetComputeEndTrialPerTrial) {
  auto m = loadModelFromString(
      "<mujoco><worldbody><body><joint name=\"x\" type=\"slide\"/><geom type=\"box\" size=\".1 .1 .1\"/></body>"
      "</worldbody></mujoco>");
  Recording c;
  Simulation sim(m.get(), nullptr, c, SimulationOptions{});
  EXPECT_EQ(c.calls, std::vector<std::string>{"configure"}) << "configure runs in the constructor, before any trial";
  for (int trial = 0; trial < 3; ++trial) {
    sim.startTrial(Vec::Zero(1), Vec::Zero(1));
    for (int k = 0; k < 100; ++k) sim.step();
    sim.endTrial();
  }
  const std::vector<std::string> expected = {
      "configure",
      "reset 0 t=0.000000", "compute", "endTrial 0 t=0.100000 x=10.100000",
      "reset 1 t=0.000000", "compute", "endTrial 1 t=0.100000 x=20.100000",
      "reset 2 t=0.000000", "compute", "endTrial 2 t=0.100000 x=30.100000",
  };
  EXPECT_EQ(c.calls, expected);
  EXPECT_EQ(c.start_states, (std::vector<double>{10, 20, 30})) << "each trial starts from its reset state";
  EXPECT_THROW(sim.endTrial(), std::logic_error) << "no open trial";
}

}  // namespace
}  // namespace robosim::sim
