// The reruns of a run at dt / 2^level that size its checks' tolerances (Run::tolerance; "How a check
// is judged" in docs/user/outputs-and-report.md): another plan() of the same const scenario with the
// same parameters, controller selection and duration, dt and the control period divided by 2^level.
// An explicit object the run owns, with its own copies of what a rerun needs, rather than a closure
// over the Runner that made the run.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "scenarios/runner.h"

namespace robosim::scenarios {

class Refiner {
 public:
  // level: the refinement of the run this refiner belongs to (0 for the run itself); trials: its
  // number of trials (the step limit counts them all); max_steps: the largest rerun it makes.
  Refiner(std::shared_ptr<const Scenario> scenario, std::shared_ptr<const ParamSet> params, double duration_s,
          double dt_s, int level, ControllerSelection controller, int trials, double max_steps);
  // Polled by each rerun between its steps, as by the run itself (SIGINT stops a long rerun too).
  void setStopRequest(std::function<bool()> stop, std::function<std::string()> reason);
  // The run at dt / 2^(level + extra), simulated and not evaluated, or nullptr when it would take more
  // than max_steps (the tolerance then stays unwidened and says so). Throws StopRequested when stopped.
  std::unique_ptr<Run> rerun(int extra) const;

 private:
  std::shared_ptr<const Scenario> scenario_;
  std::shared_ptr<const ParamSet> params_;
  double duration_s_, dt_s_;
  int level_;
  ControllerSelection controller_;
  int trials_;
  double max_steps_;
  std::function<bool()> stop_;
  std::function<std::string()> stop_reason_;
};

}  // namespace robosim::scenarios
