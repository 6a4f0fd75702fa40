#include "app/run_pipeline.h"

#include <chrono>

namespace robosim::app {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::unique_ptr<scenarios::Runner> prepareRun(const scenarios::ScenarioEntry& entry, ResolvedRun resolved,
                                              const scenarios::CostOptions& cost) {
  auto runner = std::make_unique<scenarios::Runner>(entry.make, resolved.params, resolved.duration_s, resolved.dt_s, 0,
                                                    std::move(resolved.controller));
  runner->setCostOptions(cost);
  runner->prepare();
  return runner;
}

Evaluated simulateAndEvaluate(scenarios::Runner& runner, const std::function<void()>& before_evaluating) {
  Evaluated e;
  auto phase = std::chrono::steady_clock::now();
  bool simulated = false;
  try {
    runner.simulate();
    e.simulate_s = secondsSince(phase);
    simulated = true;
    phase = std::chrono::steady_clock::now();
    if (before_evaluating) before_evaluating();
    runner.evaluate(e.report);
  } catch (const scenarios::StopRequested&) {
    e.stopped_while_evaluating = true;
  } catch (const std::exception& x) {
    const Failure f = classifyFailure(x, RunStage::kRunning);
    if (f.bad_input) e.bad_input = f;
    else e.evaluation_error = "evaluation failed: " + f.message;
  }
  (simulated ? e.evaluate_s : e.simulate_s) = secondsSince(phase);
  return e;
}

RunOutcome outcomeOf(const scenarios::Runner& runner, const Evaluated& e) {
  RunOutcome o;
  o.interrupted = runner.interrupted();
  if (e.stopped_while_evaluating) o.stop_phase = "evaluating the checks";
  if (!runner.run().completed()) o.run_failure = runner.run().failure();
  o.evaluation_error = e.evaluation_error;
  o.failed_checks = e.report.failed();
  o.required_skipped = e.report.requiredSkipped();
  return o;
}

}  // namespace robosim::app
