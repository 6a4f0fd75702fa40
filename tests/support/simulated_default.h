// A scenario's default run simulated in the test process (prepared and simulated, not evaluated):
// for tests that look at its run, its visuals or its pictures.
#pragma once

#include <memory>
#include <string>

#include "scenarios/catalog.h"
#include "scenarios/runner.h"

namespace robosim::test {

struct SimulatedDefault {
  scenarios::ScenarioInfo info;
  std::unique_ptr<scenarios::Runner> runner;
};

inline SimulatedDefault simulateDefault(const std::string& name) {
  const scenarios::ScenarioEntry& entry = scenarios::findScenario(name);
  const auto probe = entry.make();
  SimulatedDefault s{probe->info(), nullptr};
  s.runner = std::make_unique<scenarios::Runner>(entry.make, scenarios::makeParamSet(*probe), s.info.duration_s, s.info.dt_s);
  s.runner->prepare();
  s.runner->simulate();
  return s;
}

}  // namespace robosim::test
