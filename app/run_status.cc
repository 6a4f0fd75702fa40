#include "app/run_status.h"

#include <csignal>

namespace robosim::app {

RunStatus runStatus(const RunOutcome& o) {
  RunStatus s;
  const std::string& simulation_error = !o.run_failure.empty() ? o.run_failure : o.evaluation_error;
  if (o.stop_signal != 0 || o.interrupted) {
    s.status = "interrupted";
    const int sig = o.stop_signal ? o.stop_signal : SIGTERM;
    s.error = !o.run_failure.empty() ? o.run_failure
                                     : std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") +
                                           " while writing the outputs";
    s.exit_code = 128 + sig;
  } else if (!simulation_error.empty()) {
    s.status = "simulation_failed";
    s.error = simulation_error;
    // What was computed is written; if some of it could not be, that is the more urgent news.
    s.exit_code = o.output_error.empty() ? kExitSimulationFailed : kExitOutputFailed;
  } else if (!o.output_error.empty()) {
    s.status = "output_failed";
    s.error = o.output_error;
    s.exit_code = kExitOutputFailed;
  } else if (o.failed_checks > 0 || o.required_skipped > 0) {
    // A check the defaults evaluate but this run had to skip leaves the run unverified, like a failure.
    s.status = "checks_failed";
    s.exit_code = o.check ? kExitCheckFailed : kExitOk;
  } else {
    s.status = "ok";
  }
  return s;
}

}  // namespace robosim::app
