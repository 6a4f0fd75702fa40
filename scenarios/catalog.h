// Every scenario, by name, from the one list (catalog.def) the binaries, the run command, CMake and
// the tests use.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace robosim::scenarios {

struct ScenarioEntry {
  std::string name;
  std::function<std::unique_ptr<Scenario>()> make;
  // An exercise plug-in's (scenarios/exercise_loader.h): its library's absolute path, version and
  // SHA-256; empty for the catalog's.
  std::string file, version, sha256;
};

const std::vector<ScenarioEntry>& scenarioCatalog();
// A scenario of the catalog by name, or an exercise plug-in by its path (a '/' in it, or a name
// ending in .so: scenarios/exercise_plugin.h). Throws std::invalid_argument listing the catalog if the
// name is unknown, core::ConfigError (an invalid_argument too) for a plug-in that cannot be loaded.
const ScenarioEntry& findScenario(const std::string& name);

// One factory per scenario file (catalog.def).
#define ROBOSIM_SCENARIO(name, factory) std::unique_ptr<Scenario> factory();
#include "scenarios/catalog.def"
#undef ROBOSIM_SCENARIO

}  // namespace robosim::scenarios
