// Every registered controller: loads by name, sizes, finiteness, determinism.
#include <gtest/gtest.h>

#include "controllers/registry.h"
#include "sim/model_loader.h"
#include "sim/simulation.h"

namespace robosim::controllers {
namespace {

class Conformance : public ::testing::TestWithParam<ControllerEntry> {};

std::vector<double> rollout(const ControllerEntry& e, std::vector<Eigen::VectorXd>* commands) {
  auto m = sim::loadModel(e.example_model);
  auto c = makeController(e.name, e.example());
  EXPECT_EQ(c->name(), e.name);
  sim::Simulation s(m.get(), nullptr, e.example_point, *c, sim::SimulationOptions{});
  s.setStepHook([&](const mjModel*, const mjData*, const Command& cmd) {
    if (commands) commands->push_back(cmd.value);
  });
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(m->nq);
  for (int i = 0; i < m->nq; ++i) q0[i] = 0.3 + 0.5 * i;  // away from singularities
  s.reset(q0, Eigen::VectorXd::Zero(m->nv));
  for (int k = 0; k < 200; ++k) s.step();
  return std::vector<double>(s.data()->qpos, s.data()->qpos + m->nq);
}

TEST_P(Conformance, SizesFinitenessDeterminism) {
  const ControllerEntry& e = GetParam();
  std::vector<Eigen::VectorXd> commands;
  const auto a = rollout(e, &commands);
  const auto b = rollout(e, nullptr);
  EXPECT_EQ(a, b) << "two runs from the same state differ";
  auto m = sim::loadModel(e.example_model);
  ASSERT_EQ(commands.size(), 200u);
  for (const auto& c : commands) {
    ASSERT_EQ(c.size(), m->nv);
    EXPECT_TRUE(c.allFinite());
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, Conformance, ::testing::ValuesIn(controllerRegistry()),
                         [](const auto& info) { return info.param.name; });

TEST(Registry, UnknownNameListsTheRegisteredOnes) {
  try {
    makeController("no_such_controller", ControllerConfig{});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("task_frame_fl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace robosim::controllers
