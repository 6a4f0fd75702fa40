// The command line of every scenario binary (DESIGN.md, "CLI contract"): parses options and
// parameters, runs the scenario, writes summary.json, log.csv, final.png, plots/*.png and
// rollout.mp4, and returns the documented exit code.
#pragma once

#include <string>

#include "app/run_status.h"  // the exit codes
#include "scenarios/catalog.h"

namespace robosim::app {

// Runs the scenario `name` of the catalog with the process's arguments.
int runScenarioCli(const std::string& name, int argc, char** argv);
// The same for any scenario, one of the catalog or an outside project's (app/scenario_main.h).
int runScenarioCli(const scenarios::ScenarioEntry& entry, int argc, char** argv);
// An exercise's own program (app/scenario_main.h): `factory`'s scenario, its relative model files
// found beside the executable.
int runProgramScenarioCli(const std::string& name, std::unique_ptr<scenarios::Scenario> (*factory)(), int argc, char** argv);

}  // namespace robosim::app
