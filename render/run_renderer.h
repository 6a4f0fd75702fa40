// Draws a scenario's run: final.png (the last frame), rollout.mp4 (the trials one after the
// other, at their own pace) and plots/*.png, from the log and the scenario's Visuals.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "scenarios/run.h"
#include "scenarios/visuals.h"

namespace robosim::render {

// Where the time of renderRun() went [s of wall clock].
struct RenderTiming {
  double setup_s = 0;              // the offscreen context and scene
  double video_draw_s = 0;         // drawing rollout.mp4's frames (render + read back)
  double video_encode_wait_s = 0;  // waiting for the encoder thread (a full queue, the final flush)
  long video_frames = 0;
  long video_frames_layered = 0;       // of which drawn as layers (render/frame_layers.h), the rest in one pass
  double video_foreground_share = 0;   // the layered frames' foreground rectangles, a share of their pixels
  double final_png_s = 0;
  double plots_s = 0;
};

struct RunRenderOptions {
  bool png = true;   // final.png and plots/*.png
  bool mp4 = false;  // rollout.mp4
  int width = 1280, height = 720, fps = 30;
  double time_scale = 1;  // video seconds per simulated second (slow motion > 1)
  // --quality draft: frames without multisampling, about 1.6x cheaper in software rendering, with jagged
  // edges; false (final): the model's own multisampling.
  bool draft = false;
  // Frames drawn as layers where they can be (render/frame_layers.h: the same picture, at a fraction of
  // the cost); false: every frame in one pass (the comparison of the tests and the benchmark).
  bool layered = true;
  // Polled between video frames: true ends the video there (finalized, playable) and skips the
  // pictures still to draw.
  std::function<bool()> stop;
  RenderTiming* timing = nullptr;  // filled when set
};

// rollout.mp4's frames of a trial that lasts duration_s: frame k shows the trial's last row at or
// before k / (fps * time_scale) s; at least one.
long videoFramesOfTrial(double duration_s, const RunRenderOptions& o);

// The frames of a run's video (and final.png) checked against the camera the renderer fits: every
// geom's bounding sphere, every point of the drawn paths and of the trace so far must lie inside the
// image. `outside` counts the frames where something does not; `first` says what and when.
struct FramingReport {
  long frames = 0, outside = 0;
  std::string first;
};
FramingReport checkFraming(const scenarios::Run& run, const scenarios::Visuals& visuals, const RunRenderOptions& options);

// The frames showing rows `rows` of the run's log (width x height x 3 each, top row first), drawn as
// renderRun draws the video's; `layered` (if set) gets how many were drawn as layers.
std::vector<std::vector<unsigned char>> drawFrames(const scenarios::Run& run, const scenarios::Visuals& visuals,
                                                   const std::string& caption, const RunRenderOptions& options, const std::vector<size_t>& rows,
                                                   long* layered = nullptr);

// Writes into dir; appends each file written (relative to dir) to `written`. Throws
// std::runtime_error naming the file and the reason; what was written before stays listed.
void renderRun(const scenarios::Run& run, const scenarios::Visuals& visuals, const std::string& caption,
               const RunRenderOptions& options, const std::string& dir, std::vector<std::string>& written);

}  // namespace robosim::render
