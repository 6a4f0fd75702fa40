// The stages every door runs one scenario through once its request is resolved (run_request.h): the
// scenario binary and robosim.run (app/cli.cc) and each run of a sweep (sweep/sweep_run.cc).
//   prepareRun           models loaded and bound, the plan and controller built, the cost limits
//                        applied; throws for bad input (classifyFailure(e, kConfiguring))
//   simulateAndEvaluate  the trials, then the values and checks with the reruns at dt/2 and dt/4;
//                        every exception sorted by classifyFailure(e, kRunning)
//   outcomeOf            what the run came to, for runStatus (run_status.h)
// What is written of a run (summary.json by buildSummary, log.csv, pictures) is the door's.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "app/run_request.h"
#include "app/run_status.h"
#include "scenarios/catalog.h"
#include "scenarios/runner.h"

namespace robosim::app {

std::unique_ptr<scenarios::Runner> prepareRun(const scenarios::ScenarioEntry& entry, ResolvedRun resolved,
                                              const scenarios::CostOptions& cost = {});

struct Evaluated {
  scenarios::Report report;
  bool stopped_while_evaluating = false;  // a stop request met in a rerun: the checks so far are kept
  std::optional<Failure> bad_input;       // bad input that showed only while running: the run is refused
  std::string evaluation_error;           // "evaluation failed: ..."; "" if not
  double simulate_s = 0, evaluate_s = 0;
};

// `before_evaluating` (may be empty) is called between the simulation and the evaluation (progress).
Evaluated simulateAndEvaluate(scenarios::Runner& runner, const std::function<void()>& before_evaluating = {});

// The outcome of an evaluated run (the stop signal, output error and --check are the door's to add).
RunOutcome outcomeOf(const scenarios::Runner& runner, const Evaluated& evaluated);

}  // namespace robosim::app
