#include "app/run_status.h"

#include <csignal>
#include <cstdio>

#include "core/errors.h"
#include "scenarios/runner.h"
#include "sim/recorder.h"

namespace robosim::app {

Failure classifyFailure(const std::exception& e, RunStage stage) {
  Failure f;
  f.message = e.what();
  const bool column = dynamic_cast<const sim::UnknownColumnError*>(&e) != nullptr;
  const bool model = dynamic_cast<const core::ModelError*>(&e) != nullptr;
  switch (stage) {
    case RunStage::kConfiguring:
      f.bad_input = true;
      f.kind = column ? "column" : model ? "model" : "param";
      break;
    case RunStage::kOpeningOutput:
      f.bad_input = true;
      f.kind = "output";
      break;
    case RunStage::kRunning:
      f.bad_input = column || dynamic_cast<const core::ConfigError*>(&e) != nullptr;
      f.kind = column ? "column" : f.bad_input ? "param" : "evaluation";
      break;
  }
  return f;
}

RunStatus runStatus(const RunOutcome& o) {
  RunStatus s;
  const std::string& simulation_error = !o.run_failure.empty() ? o.run_failure : o.evaluation_error;
  if (o.timed_out_s > 0) {
    s.status = "timed_out";
    char limit[64];
    std::snprintf(limit, sizeof(limit), "timed out after %g s (--timeout)", o.timed_out_s);
    s.error = !o.run_failure.empty() ? o.run_failure
                                     : std::string(limit) + " while " + (o.stop_phase.empty() ? "writing the outputs" : o.stop_phase);
    s.exit_code = kExitTimedOut;
  } else if (o.stop_signal != 0 || o.interrupted) {
    s.status = "interrupted";
    const int sig = o.stop_signal ? o.stop_signal : SIGTERM;
    s.error = !o.run_failure.empty() ? o.run_failure
                                     : std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                                           " while " + (o.stop_phase.empty() ? "writing the outputs" : o.stop_phase);
    s.exit_code = exitCodeForSignal(sig);
  } else if (!simulation_error.empty()) {
    s.status = "simulation_failed";
    s.error = simulation_error;
    // What was computed is written; if some of it could not be, that is the more urgent news.
    s.exit_code = o.output_error.empty() ? kExitSimulationFailed : kExitOutputFailed;
  } else if (!o.output_error.empty()) {
    s.status = "output_failed";
    s.error = o.output_error;
    s.exit_code = kExitOutputFailed;
  } else if (o.failed_checks > 0) {
    s.status = "checks_failed";
    s.exit_code = o.check ? kExitCheckFailed : kExitOk;
  } else if (o.required_skipped > 0) {
    // Nothing failed, but a check the defaults evaluate had to be skipped (the run too short for
    // it): unverified, so not ok; under --check it fails like a failed check.
    s.status = "incomplete";
    s.exit_code = o.check ? kExitCheckFailed : kExitOk;
  } else {
    s.status = "ok";
  }
  return s;
}

RunStatus badInputStatus(const Failure& failure) {
  RunStatus s;
  s.status = "bad_input";
  s.error = failure.message;
  s.exit_code = kExitBadInput;
  s.kind = failure.kind;
  return s;
}

PythonReport pythonReport(const RunStatus& s) {
  if (s.status == "bad_input") {
    return s.kind == "model" ? PythonReport::kModelError : s.kind == "output" ? PythonReport::kOSError : PythonReport::kParamError;
  }
  if (s.exit_code == kExitOutputFailed) return PythonReport::kOSError;
  return PythonReport::kResult;
}

}  // namespace robosim::app
