// One run of a sweep, in the sweep's process: the scenario planned, simulated and evaluated by the
// scenario library's Runner exactly as its binary does (the reruns at dt/2 and dt/4 that size the
// tolerances included), and only what the sweep keeps — the values, the checks' verdicts, the
// status — returned as a row; the log is dropped with the run.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scenarios/catalog.h"
#include "scenarios/runner.h"
#include "sweep/log_metrics.h"
#include "sweep/sweep_spec.h"

namespace robosim::sweep {

// What every run of a sweep shares: the scenario, its parameters after --config and --set, the
// duration and step, and the controller (--controller ...).
struct SweepBase {
  const scenarios::ScenarioEntry* entry = nullptr;
  std::shared_ptr<const scenarios::ParamSet> params;
  double duration_s = 0, dt_s = 0;
  scenarios::ControllerSelection controller;
  std::vector<LogMetric> metrics;  // --metric: figures of each run's log, after the summary's values
};

// A row of sweep.csv as cells (the numbers already formatted: the shortest text that round-trips).
struct RunRow {
  long index = 0;
  std::vector<std::string> swept;                             // the swept values, in sweptColumns() order
  std::vector<std::pair<std::string, std::string>> values;    // summary.json "values", flattened: "p_half[0]",
                                                              // then the --metric columns
  int passed = 0, failed = 0, skipped = 0;
  std::vector<std::string> failed_checks;
  // ok | checks_failed | incomplete | simulation_failed | interrupted (as the scenario binary says),
  // or bad_input (the scenario refused this point's parameters)
  std::string status;
  std::string error;
  double wall_s = 0;
};

// Runs `point`. Bad input for this point (a swept value the scenario refuses) is a row with status
// bad_input, a divergence one with simulation_failed; `stop` (polled between steps) ends it as
// interrupted. Never throws for what the run meets.
// keep_dir non-empty (--keep-runs): the run's summary.json and log.csv are written there too.
RunRow runOne(const SweepBase& base, const RunPoint& point, const std::function<bool()>& stop,
              const std::string& keep_dir = "");

// A row as JSON and back (what an MPI rank sends rank 0).
nlohmann::json rowToJson(const RunRow& row);
RunRow rowFromJson(const nlohmann::json& j);

// The shortest text of a number that reads back as the same double, "" for NaN or a null.
std::string cell(double v);
// A JSON value flattened into (column, cell) pairs: numbers as they are, arrays as name[i] (nested
// ones name[i][j]), booleans 1/0, null "", strings as they are.
void flatten(const std::string& name, const nlohmann::json& v, std::vector<std::pair<std::string, std::string>>& out);

}  // namespace robosim::sweep
