// Loading an exercise plug-in (scenarios/exercise_plugin.h) named by its path at any door: the shared
// library opened, its interface version and factory checked, its scenario made once to see that it
// describes itself, and its entry offered as a catalog scenario's — with its relative model files
// found beside the library (relocatedScenario). Every problem is core::ConfigError (bad input, exit 2)
// naming the file and what is wrong.
#pragma once

#include <memory>
#include <string>

#include "scenarios/catalog.h"

namespace robosim::scenarios {

// True when `name` names a file rather than a scenario of the catalog: it holds a '/' or ends with
// ".so" (a library in the working directory is ./libpendulum.so).
bool isExercisePath(const std::string& name);

// Loads the plug-in at `path` once per process (later calls return the same entry; the library stays
// loaded until the process ends). Throws core::ConfigError.
const ScenarioEntry& loadExercisePlugin(const std::string& path);

// `scenario` with its relative model files (info().model, controller_model, defaultModel()) made
// absolute under `model_dir`: what an exercise outside the catalog runs as.
std::unique_ptr<Scenario> relocatedScenario(std::unique_ptr<Scenario> scenario, const std::string& model_dir);

}  // namespace robosim::scenarios
