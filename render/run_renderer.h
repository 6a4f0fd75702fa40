// Draws a scenario's run: final.png (the last frame), rollout.mp4 (the trials one after the
// other, at their own pace) and plots/*.png, from the log and the scenario's Visuals.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scenarios/run.h"
#include "scenarios/visuals.h"

namespace robosim::render {

struct RunRenderOptions {
  bool png = true;   // final.png and plots/*.png
  bool mp4 = false;  // rollout.mp4
  int width = 1280, height = 720, fps = 30;
  double time_scale = 1;  // video seconds per simulated second (slow motion > 1)
  // Polled between video frames: true ends the video there (finalized, playable) and skips the
  // pictures still to draw.
  std::function<bool()> stop;
};

// Writes into dir; appends each file written (relative to dir) to `written`. Throws
// std::runtime_error naming the file and the reason; what was written before stays listed.
void renderRun(const scenarios::Run& run, const scenarios::Visuals& visuals, const std::string& caption,
               const RunRenderOptions& options, const std::string& dir, std::vector<std::string>& written);

}  // namespace robosim::render
