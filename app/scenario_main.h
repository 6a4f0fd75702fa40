// main() of an exercise of one's own, in an outside project that links robosim::scenarios: the
// standard command line of every scenario binary (--help, --set, --controller, --check, --render,
// summary.json, report.html, the exit codes) for a scenario that is not in robosim's catalog.
//
//   std::unique_ptr<robosim::scenarios::Scenario> makeMyExercise();   // scenarios/scenario.h
//   ROBOSIM_SCENARIO_MAIN(my_exercise, makeMyExercise)
//
// (robosim-new scenario NAME DIR writes such a project: docs/user/own-controller.md.)
#pragma once

#include "app/cli.h"

#define ROBOSIM_SCENARIO_MAIN(name, factory)                                   \
  int main(int argc, char** argv) {                                            \
    return ::robosim::app::runProgramScenarioCli(#name, &factory, argc, argv); \
  }
