// What a run's outcome means, for every door: summary.json's "status" and "error", the binary's exit
// code, the sweep row's status (the same word) and what robosim.run does with it (a Result, or an
// exception for bad input and unwritable outputs). The table of exit codes of docs/user/command-line.md in code:
//   classifyFailure  an exception a run met, sorted into bad input or a failure of the run
//   runStatus        a run that was not refused: its status from what happened
//   badInputStatus   a refused run: status bad_input, exit 2
#pragma once

#include <exception>
#include <string>

namespace robosim::app {

constexpr int kExitOk = 0;
constexpr int kExitCheckFailed = 1;      // with --check: a check failed, or one the defaults evaluate was skipped
constexpr int kExitBadInput = 2;         // usage, parameter, model, configuration, output folder
constexpr int kExitSimulationFailed = 3; // divergence, a singularity the controller cannot handle
constexpr int kExitOutputFailed = 4;     // an output (log, render, summary) could not be written
constexpr int kExitTimedOut = 124;       // --timeout S ran out (as GNU timeout reports it)

// The exit code of a run stopped by `signal` (SIGINT 130, SIGTERM 143), as a shell reports a process
// the signal killed.
constexpr int exitCodeForSignal(int signal) { return 128 + signal; }

// Where in a run an exception was met: what it means depends on it.
enum class RunStage {
  kConfiguring,   // options, parameters, models, plan, controller: every exception is bad input
  kOpeningOutput, // the output folder made, locked, an interrupted commit finished: bad input (output)
  kRunning,       // simulating and evaluating: bad input only where it shows only now, else a failure
};

// An exception sorted: bad input (the run is refused, exit 2) or a failure of the run itself.
struct Failure {
  bool bad_input = false;
  // bad input: "model" (a model that does not fit: core::ModelError), "output" (the output folder),
  // "column" (a log column read but not logged), "param" otherwise; a failure: "evaluation".
  std::string kind;
  std::string message;  // the exception's text
};

// The one place exceptions become outcomes. While running, bad input is core::ConfigError (a command
// on a passive dof, a plug-in that misbehaves) or sim::UnknownColumnError (a column read but not
// logged); anything else is a failed evaluation (status simulation_failed).
Failure classifyFailure(const std::exception& e, RunStage stage);

// How a run that was not refused ended.
struct RunOutcome {
  int stop_signal = 0;           // SIGINT or SIGTERM that asked the run to stop; 0: none
  bool interrupted = false;      // the simulation stopped at a stop request (run_failure says where)
  double timed_out_s = 0;        // > 0: the stop request was --timeout's, after this many seconds
  std::string stop_phase;        // where a stop request after the simulation was met: "evaluating the checks"; "": writing
  std::string run_failure;       // why the simulation did not complete (divergence, ...); "" if it did
  std::string evaluation_error;  // the evaluation of a completed run threw; "" if not
  std::string output_error;     // the outputs that could not be written; "" if none
  int failed_checks = 0;
  int required_skipped = 0;     // checks the defaults evaluate that this run had to skip
  bool check = false;           // --check
};

struct RunStatus {
  // ok | checks_failed | incomplete | simulation_failed | output_failed | interrupted | timed_out | bad_input
  std::string status;
  std::string error;   // summary.json "error" ("" for ok, checks_failed and incomplete)
  int exit_code = kExitOk;
  std::string kind;    // bad_input: Failure::kind
};

// Interrupted before a simulation failure before an output failure before the checks; a simulation
// failure whose outputs could not all be written exits 4, an interrupted run always 128 + signal.
RunStatus runStatus(const RunOutcome& outcome);
// A refused run: status bad_input, exit 2, the error the failure's message.
RunStatus badInputStatus(const Failure& failure);

// What robosim.run does with a status: hands back a Result, or raises.
enum class PythonReport { kResult, kParamError, kModelError, kOSError };
PythonReport pythonReport(const RunStatus& status);

}  // namespace robosim::app
