// The one builder of summary.json (DESIGN.md's contract; docs/user/outputs-and-report.md): what the run decided
// (scenarios::summaryJson: the scenario, parameters, values, checks, notes), then its status, the
// files written and where the time went. The binary, robosim.run and a sweep's --keep-runs folders all
// write what it builds.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/run_status.h"
#include "render/run_renderer.h"
#include "scenarios/catalog.h"
#include "scenarios/runner.h"

namespace robosim::app {

// Where a run's wall time went [s], for summary.json "timing".
struct RunTiming {
  double simulate_s = 0, evaluate_s = 0, log_s = 0;
  render::RenderTiming render;
  double total_s = 0;  // the process (or the call) until summary.json, start-up included
};

struct SummaryFiles {
  std::vector<std::string> outputs;  // relative to the output folder, summary.json first
  std::string output_error;          // the outputs that could not be written; "" none
  std::string render_quality;        // final | draft; "" when nothing was drawn
};

// `entry`: the scenario as the door found it; an exercise plug-in's is recorded ("exercise_plugin":
// file, version, sha256). `extra` (an embedding's additions) is merged in last.
nlohmann::json buildSummary(const scenarios::ScenarioEntry& entry, const scenarios::Runner& runner,
                            const scenarios::Report& report, const RunStatus& status, const SummaryFiles& files,
                            const RunTiming& timing, const nlohmann::json& extra = nlohmann::json::object());

// summary.json's text: strings from outside (a model path, a --set text) may hold bytes that are not
// UTF-8; they are written with U+FFFD in their place, so that the file is always valid JSON.
std::string summaryText(const nlohmann::json& summary);

}  // namespace robosim::app
