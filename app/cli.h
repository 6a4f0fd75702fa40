// The command line of every scenario binary (DESIGN.md, "CLI contract"): parses options and
// parameters, runs the scenario, writes summary.json, log.csv, final.png, plots/*.png and
// rollout.mp4, and returns the documented exit code.
#pragma once

#include <string>

namespace robosim::app {

constexpr int kExitOk = 0;
constexpr int kExitCheckFailed = 1;      // with --check: a check failed, or one the defaults evaluate was skipped
constexpr int kExitBadInput = 2;         // usage, parameter, model, configuration, output folder
constexpr int kExitSimulationFailed = 3; // divergence, a singularity the controller cannot handle
constexpr int kExitOutputFailed = 4;     // an output (log, render, summary) could not be written

// Runs the scenario `name` of the catalog with the process's arguments.
int runScenarioCli(const std::string& name, int argc, char** argv);

}  // namespace robosim::app
