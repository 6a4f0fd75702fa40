#include "scenarios/catalog.h"

#include <stdexcept>

#include "scenarios/exercise_loader.h"

namespace robosim::scenarios {

const std::vector<ScenarioEntry>& scenarioCatalog() {
  static const std::vector<ScenarioEntry> entries = {
#define ROBOSIM_SCENARIO(name, factory) {#name, factory, "", "", ""},
#include "scenarios/catalog.def"
#undef ROBOSIM_SCENARIO
  };
  return entries;
}

const ScenarioEntry& findScenario(const std::string& name) {
  if (isExercisePath(name)) return loadExercisePlugin(name);
  std::string names;
  for (const auto& e : scenarioCatalog()) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown scenario '" + name + "' (scenarios: " + names + ")");
}

}  // namespace robosim::scenarios
