#include "app/summary.h"

namespace robosim::app {

nlohmann::json buildSummary(const scenarios::ScenarioEntry& entry, const scenarios::Runner& runner,
                            const scenarios::Report& report, const RunStatus& status, const SummaryFiles& files,
                            const RunTiming& timing, const nlohmann::json& extra) {
  nlohmann::json summary = scenarios::summaryJson(runner, report);
  if (!entry.file.empty()) {
    summary["exercise_plugin"] = {{"file", entry.file}, {"name", entry.name}, {"version", entry.version}, {"sha256", entry.sha256}};
  }
  summary["status"] = status.status;
  if (!status.error.empty()) summary["error"] = status.error;
  if (!files.output_error.empty()) summary["output_error"] = files.output_error;
  summary["outputs"] = files.outputs;
  summary["timing"] = {{"simulate_s", timing.simulate_s},
                       {"evaluate_s", timing.evaluate_s},
                       {"log_s", timing.log_s},
                       {"render_setup_s", timing.render.setup_s},
                       {"video_draw_s", timing.render.video_draw_s},
                       {"video_encode_wait_s", timing.render.video_encode_wait_s},
                       {"video_frames", timing.render.video_frames},
                       {"video_frames_layered", timing.render.video_frames_layered},
                       {"video_foreground_share", timing.render.video_foreground_share},
                       {"final_png_s", timing.render.final_png_s},
                       {"plots_s", timing.render.plots_s},
                       {"total_s", timing.total_s}};
  if (!files.render_quality.empty()) summary["render_quality"] = files.render_quality;  // how the pictures were drawn
  for (const auto& [key, value] : extra.items()) summary[key] = value;
  return summary;
}

std::string summaryText(const nlohmann::json& summary) {
  return summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace robosim::app
