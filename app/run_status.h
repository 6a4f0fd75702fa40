// What a run's outcome means: summary.json's "status" and "error", and the exit code — the
// README's table ("Exit codes and failure behaviour") in one function.
#pragma once

#include <string>

namespace robosim::app {

constexpr int kExitOk = 0;
constexpr int kExitCheckFailed = 1;      // with --check: a check failed, or one the defaults evaluate was skipped
constexpr int kExitBadInput = 2;         // usage, parameter, model, configuration, output folder
constexpr int kExitSimulationFailed = 3; // divergence, a singularity the controller cannot handle
constexpr int kExitOutputFailed = 4;     // an output (log, render, summary) could not be written

// How a run that was not refused ended.
struct RunOutcome {
  int stop_signal = 0;           // SIGINT or SIGTERM that asked the run to stop; 0: none
  bool interrupted = false;      // the simulation stopped at a stop request (run_failure says where)
  std::string stop_phase;        // where a stop request after the simulation was met: "evaluating the checks"; "": writing
  std::string run_failure;       // why the simulation did not complete (divergence, ...); "" if it did
  std::string evaluation_error;  // the evaluation of a completed run threw; "" if not
  std::string output_error;     // the outputs that could not be written; "" if none
  int failed_checks = 0;
  int required_skipped = 0;     // checks the defaults evaluate that this run had to skip
  bool check = false;           // --check
};

struct RunStatus {
  std::string status;  // ok | checks_failed | incomplete | simulation_failed | output_failed | interrupted
  std::string error;   // summary.json "error" ("" for ok, checks_failed and incomplete)
  int exit_code = kExitOk;
};

// Interrupted before a simulation failure before an output failure before the checks; a simulation
// failure whose outputs could not all be written exits 4, an interrupted run always 128 + signal.
RunStatus runStatus(const RunOutcome& outcome);

}  // namespace robosim::app
