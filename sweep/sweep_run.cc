#include "sweep/sweep_run.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <filesystem>

#include "app/run_pipeline.h"
#include "app/run_status.h"
#include "app/summary.h"
#include "report/atomic_file.h"

namespace robosim::sweep {

std::string cell(double v) {
  if (std::isnan(v)) return "";
  // The shortest text that reads back as the same double ("0.52", not %.17g's "0.52000000000000002").
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, end) : std::string();
}

void flatten(const std::string& name, const nlohmann::json& v, std::vector<std::pair<std::string, std::string>>& out) {
  if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i) flatten(name + "[" + std::to_string(i) + "]", v[i], out);
  } else if (v.is_object()) {
    for (const auto& [k, x] : v.items()) flatten(name + "." + k, x, out);
  } else if (v.is_boolean()) {
    out.emplace_back(name, v.get<bool>() ? "1" : "0");
  } else if (v.is_number()) {
    out.emplace_back(name, cell(v.get<double>()));
  } else if (v.is_string()) {
    out.emplace_back(name, v.get<std::string>());
  } else {
    out.emplace_back(name, "");
  }
}

nlohmann::json rowToJson(const RunRow& r) {
  return {{"index", r.index},   {"swept", r.swept},   {"values", r.values},         {"passed", r.passed},
          {"failed", r.failed}, {"skipped", r.skipped}, {"failed_checks", r.failed_checks}, {"status", r.status},
          {"error", r.error},   {"wall_s", r.wall_s}};
}

RunRow rowFromJson(const nlohmann::json& j) {
  RunRow r;
  r.index = j.at("index").get<long>();
  r.swept = j.at("swept").get<std::vector<std::string>>();
  r.values = j.at("values").get<std::vector<std::pair<std::string, std::string>>>();
  r.passed = j.at("passed").get<int>();
  r.failed = j.at("failed").get<int>();
  r.skipped = j.at("skipped").get<int>();
  r.failed_checks = j.at("failed_checks").get<std::vector<std::string>>();
  r.status = j.at("status").get<std::string>();
  r.error = j.at("error").get<std::string>();
  r.wall_s = j.at("wall_s").get<double>();
  return r;
}

namespace {

// The sweep's columns of one evaluated run: the summary's values, then the --metric figures.
void addValues(const SweepBase& base, const scenarios::Run& run, const scenarios::Report& report, bool finished, RunRow& row) {
  for (const auto& [key, value] : report.values().items()) flatten(key, value, row.values);
  // The log's figures of a run that ran to its end (a diverged run's rows up to the divergence
  // would give a settling time of something else): an empty cell otherwise.
  for (const auto& metric : base.metrics) {
    if (report.values().contains(metric.name)) {
      row.error += (row.error.empty() ? "" : "; ") + std::string("--metric ") + metric.name +
                   ": the summary has a value of that name (left out)";
      continue;
    }
    row.values.emplace_back(metric.name, finished ? cell(evaluateMetric(run, metric)) : "");
  }
  row.passed = report.passed();
  row.failed = report.failed();
  row.skipped = report.skipped();
  for (const auto& c : report.checks()) {
    if (!c.passed() && !c.skippedCheck()) row.failed_checks.push_back(c.name);
  }
}

// --keep-runs: the run's summary.json (the binary's builder) and log.csv in `dir`.
void keepRun(const scenarios::ScenarioEntry& entry, const scenarios::Runner& runner, const app::Evaluated& evaluated, const app::RunStatus& status,
             const std::string& dir) {
  // runs/ was made a real folder before the runs (tools/sweep.cc); runs/INDEX is made here, and no
  // link in either is followed (report/atomic_file.h).
  report::requireRealFolder(dir);
  report::writeThroughTemporary(dir + "/log.csv", [&](const std::string& at) { runner.run().log().writeCsv(at, runner.csvRows()); });
  app::RunTiming timing;
  timing.simulate_s = evaluated.simulate_s;
  timing.evaluate_s = evaluated.evaluate_s;
  timing.total_s = evaluated.simulate_s + evaluated.evaluate_s;
  const nlohmann::json summary = app::buildSummary(entry, runner, evaluated.report, status, {{"summary.json", "log.csv"}, "", ""}, timing);
  report::writeFileAtomically(dir + "/summary.json", app::summaryText(summary));
}

}  // namespace

RunRow runOne(const SweepBase& base, const RunPoint& point, const std::function<bool()>& stop, const std::string& keep_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  RunRow row;
  row.index = point.index;
  for (const auto& [key, value] : point.values) row.swept.push_back(cell(value));
  const auto finish = [&](const app::RunStatus& status) {
    row.status = status.status;
    row.error = status.error + (row.error.empty() || status.error.empty() ? "" : "; ") + row.error;
    row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return row;
  };
  std::unique_ptr<scenarios::Runner> runner;
  try {
    app::ResolvedRun resolved(*base.params);
    applyPoint(point, resolved.params);
    resolved.duration_s = base.duration_s;
    resolved.dt_s = base.dt_s;
    resolved.controller = base.controller;
    runner = app::prepareRun(*base.entry, std::move(resolved));
  } catch (const std::exception& e) {
    return finish(app::badInputStatus(app::classifyFailure(e, app::RunStage::kConfiguring)));
  }
  runner->setStopRequest(stop, [] { return std::string("the sweep was stopped"); });
  const app::Evaluated evaluated = app::simulateAndEvaluate(*runner);
  if (evaluated.bad_input) return finish(app::badInputStatus(*evaluated.bad_input));
  app::RunOutcome outcome = app::outcomeOf(*runner, evaluated);
  outcome.interrupted = outcome.interrupted || evaluated.stopped_while_evaluating;
  const app::RunStatus status = app::runStatus(outcome);
  addValues(base, runner->run(), evaluated.report, runner->run().completed() && !outcome.interrupted, row);
  if (!keep_dir.empty() && status.status != "interrupted") {
    try {
      keepRun(*base.entry, *runner, evaluated, status, keep_dir);
    } catch (const std::exception& e) {
      row.error += (row.error.empty() ? "" : "; ") + std::string("--keep-runs: ") + e.what();
    }
  }
  return finish(status);
}

}  // namespace robosim::sweep
