// Every registered controller, on the model of its own scenario: loads by name, declares
// consistent sizes, produces finite commands only on actuated dofs, is deterministic, and its
// closed-loop step (compute included) allocates nothing.
#include <cstdlib>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "controllers/registry.h"
#include "core/errors.h"
#include "core/params.h"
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

ClosedLoop make(const ControllerFactory& f, sim::Integrator integrator = sim::Integrator::kRK4) {
  ClosedLoop s;
  const ControllerExample e = f.example();
  s.plant = sim::loadModel(e.model);
  if (!e.controller_model.empty()) s.controller_model = sim::loadModel(e.controller_model);
  s.controller = makeController(f.name, e.task, e.set);
  sim::SimulationOptions o;
  o.integrator = integrator;
  o.actuated_joints = e.actuated;
  s.sim = std::make_unique<sim::Simulation>(s.plant.get(), s.controller_model.get(), *s.controller, o);
  const Eigen::VectorXd q0 = Eigen::Map<const Eigen::VectorXd>(e.q0.data(), e.q0.size());
  s.sim->startTrial(q0, Eigen::VectorXd::Zero(s.plant->nv));
  return s;
}

class Conformance : public ::testing::TestWithParam<ControllerFactory> {};
}  // namespace

// Test output names the controller, not the factory's bytes.
void PrintTo(const ControllerFactory& f, std::ostream* os) { *os << f.name; }

namespace {

TEST_P(Conformance, NameSizesFinitenessAndPassiveDofs) {
  const ControllerFactory& e = GetParam();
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
  // Through volatile pointers: a compiler may elide an allocation whose result is never used.
  void* volatile p = std::malloc(24);
  std::free(p);
  std::vector<double>* volatile v = new std::vector<double>(100);
  delete v;
  EXPECT_GE(counter.count(), 3);
}

// A task without what the controller reads from it is a ConfigError saying what is missing; a
// controller that reads nothing from the task (energy shaping) is built from an empty one.
TEST_P(Conformance, ATaskWithoutWhatItNeedsIsAConfigErrorNamingIt) {
  const ControllerFactory& f = GetParam();
  const core::Task empty;
  if (f.needs.empty()) {
    EXPECT_NO_THROW(makeController(f.name, empty)) << f.name << " declares that it needs nothing from the task";
    return;
  }
  try {
    makeController(f.name, empty);
    FAIL() << f.name << " was built from an empty task, but declares it needs " << f.needs;
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(f.name), std::string::npos) << e.what();
  }
}

// Every parameter is declared with a meaning and its default is valid; an unknown key is refused
// naming the valid ones.
TEST_P(Conformance, ParametersAreDeclaredAndUnknownOnesRefused) {
  const ControllerFactory& f = GetParam();
  core::ParamSet p = controllerParams(f);
  for (const core::ParamSpec& s : f.params) {
    EXPECT_FALSE(s.meaning.empty()) << f.name << "." << s.key;
    if (s.kind == core::ParamSpec::Kind::kNumber || s.kind == core::ParamSpec::Kind::kVector) {
      EXPECT_NO_THROW(p.setNumbers(s.key, s.number_default, "the default")) << f.name << "." << s.key << " default out of range";
    }
  }
  try {
    p.setAssignment("no_such_key=1", "--controller-set");
    FAIL();
  } catch (const core::ParamError& e) {
    for (const core::ParamSpec& s : f.params) EXPECT_NE(std::string(e.what()).find(s.key), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, Conformance, ::testing::ValuesIn(controllerRegistry()),
                         [](const auto& info) { return info.param.name; });

TEST(Registry, UnknownNameListsTheRegisteredOnes) {
  try {
    makeController("no_such_controller", core::Task{});
    FAIL();
  } catch (const core::ConfigError& e) {
    for (const auto& entry : controllerRegistry()) {
      EXPECT_NE(std::string(e.what()).find(entry.name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace robosim::controllers
