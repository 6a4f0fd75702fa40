// The shared command line of every scenario binary (DESIGN.md, "CLI contract"):
// parses options and parameters, runs the scenario, writes summary.json, log.csv,
// final.png, plots/*.png and rollout.mp4, and returns the documented exit code.
#pragma once

#include "scenarios/scenario.h"

namespace robosim::scenarios {

// Exit codes.
constexpr int kExitOk = 0;
constexpr int kExitCheckFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitSimulationFailed = 3;

int runScenario(Scenario& scenario, int argc, char** argv);

}  // namespace robosim::scenarios
