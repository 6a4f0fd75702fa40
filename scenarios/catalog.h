// Every scenario, by name, from the one list (catalog.def) the binaries, the run command, CMake and
// the tests use.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace robosim::scenarios {

struct ScenarioEntry {
  std::string name;
  std::unique_ptr<Scenario> (*make)();
};

const std::vector<ScenarioEntry>& scenarioCatalog();
// Throws std::invalid_argument listing the catalog if the name is unknown.
const ScenarioEntry& findScenario(const std::string& name);

// One factory per scenario file (catalog.def).
#define ROBOSIM_SCENARIO(name, factory) std::unique_ptr<Scenario> factory();
#include "scenarios/catalog.def"
#undef ROBOSIM_SCENARIO

}  // namespace robosim::scenarios
