// Every registered controller, on the model of its own scenario: loads by name, declares
// consistent sizes, produces finite commands only on actuated dofs, is deterministic, and its
// closed-loop step (compute included) allocates nothing.
#include <cstdlib>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/registry.h"
#include "core/errors.h"
#include "sim/model_loader.h"
#include "sim/simulation.h"
#include "tests/support/alloc_counter.h"

namespace robosim::controllers {
namespace {

struct ClosedLoop {
  sim::ModelPtr plant, controller_model;
  std::unique_ptr<core::Controller> controller;
  std::unique_ptr<sim::Simulation> sim;
};

ClosedLoop make(const ControllerEntry& e, sim::Integrator integrator = sim::Integrator::kRK4) {
  ClosedLoop s;
  s.plant = sim::loadModel(e.example_model);
  if (!e.example_controller_model.empty()) s.controller_model = sim::loadModel(e.example_controller_model);
  s.controller = makeController(e.name, e.example());
  sim::SimulationOptions o;
  o.integrator = integrator;
  o.actuated_joints = e.example_actuated;
  s.sim = std::make_unique<sim::Simulation>(s.plant.get(), s.controller_model.get(), *s.controller, o);
  const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(e.example_q0.data(), e.example_q0.size());
  s.sim->startTrial(q0, Eigen::VectorXd::Zero(s.plant->nv));
  return s;
}

class Conformance : public ::testing::TestWithParam<ControllerEntry> {};

TEST_P(Conformance, NameSizesFinitenessAndPassiveDofs) {
  const ControllerEntry& e = GetParam();
  ClosedLoop s = make(e);
  EXPECT_EQ(s.controller->name(), e.name);
  std::set<std::string> names;
  for (const auto& v : s.controller->signals()) EXPECT_TRUE(names.insert(v.name).second) << "signal " << v.name << " twice";
  for (const auto& v : s.controller->state()) EXPECT_TRUE(names.insert(v.name).second) << "state " << v.name << " twice";
  long rows = 0;
  s.sim->setHook([&](const sim::Sample& x) {
    ++rows;
    ASSERT_EQ(x.command.value.size(), s.plant->nv);
    EXPECT_TRUE(x.command.value.allFinite());
    for (int i = 0; i < s.plant->nv; ++i) {
      if (!s.sim->actuated()[i]) {
        EXPECT_EQ(x.command.value[i], 0.0) << "command on passive dof " << i;
      }
    }
    EXPECT_EQ(x.signals.size(), static_cast<Eigen::Index>(s.controller->signals().size()));
    EXPECT_EQ(x.state.size(), static_cast<Eigen::Index>(s.controller->state().size()));
    EXPECT_TRUE(x.signals.allFinite());
    EXPECT_TRUE(x.state.allFinite());
  });
  for (int k = 0; k < 200; ++k) s.sim->step();
  s.sim->endTrial();
  EXPECT_EQ(rows, 201);
}

TEST_P(Conformance, Deterministic) {
  ClosedLoop a = make(GetParam()), b = make(GetParam());
  for (int k = 0; k < 300; ++k) {
    a.sim->step();
    b.sim->step();
  }
  for (int i = 0; i < a.plant->nq; ++i) EXPECT_EQ(a.sim->data()->qpos[i], b.sim->data()->qpos[i]);
  EXPECT_EQ(a.sim->controllerState(), b.sim->controllerState());
}

TEST_P(Conformance, TheClosedLoopStepAllocatesNothing) {
  for (auto integrator : {sim::Integrator::kRK4, sim::Integrator::kEuler}) {
    ClosedLoop s = make(GetParam(), integrator);
    s.sim->step();  // warm-up
    test::AllocationCounter counter;
    for (int k = 0; k < 200; ++k) s.sim->step();
    EXPECT_EQ(counter.count(), 0) << "compute() or the step allocated";
  }
}

// The counter itself must see allocations (by malloc, new and C code), or the test above could not fail.
TEST(AllocationCounter, CountsAllocationsOfEveryKind) {
  test::AllocationCounter counter;
  void* volatile p = std::malloc(24);
  std::free(p);
  delete new std::vector<double>(100);
  EXPECT_GE(counter.count(), 3);
}

TEST_P(Conformance, RefusesAnotherControllersParameters) {
  const ControllerEntry& e = GetParam();
  for (const auto& other : controllerRegistry()) {
    if (other.name == e.name) continue;
    EXPECT_THROW(makeController(e.name, other.example()), core::ConfigError) << e.name << " took " << other.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, Conformance, ::testing::ValuesIn(controllerRegistry()),
                         [](const auto& info) { return info.param.name; });

TEST(Registry, UnknownNameListsTheRegisteredOnes) {
  try {
    makeController("no_such_controller", PidParams{});
    FAIL();
  } catch (const core::ConfigError& e) {
    for (const auto& entry : controllerRegistry()) {
      EXPECT_NE(std::string(e.what()).find(entry.name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace robosim::controllers
