// The data of a run's plots for the report's interactive charts (plots/plot_data.json): the same
// series the PNGs draw, decimated so that a page of every run stays a few MB, with where each
// series comes from (its logged column and trial, for the readout) and how the video's time maps
// onto the plots' time (for the cursor that follows rollout.mp4).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/line_plot.h"

namespace robosim::render {

// What a plot's x is: the run's time (trials one after another), the time within a trial, or
// something else (a path's x, a noise level, a trial's number), which the video does not drive.
enum class PlotAxis { kRunTime, kTrialTime, kOther };

// Where one series' points come from.
struct SeriesSource {
  std::string column;  // the logged column ("" = computed by the scenario, not a log column)
  int trial = -1;      // >= 0: that trial's rows (0-based), x the time within it; -1: not one trial
  std::string unit;    // of y, for the readout ("" = none)
  std::vector<double> t_s;  // a path (x-y) from the log: each point's time (within `trial`, or of the run)
};

struct InteractivePlot {
  std::string file;  // the PNG under plots/, e.g. "task_error.png"
  PlotSpec spec;     // exactly what the PNG was drawn from
  PlotAxis axis = PlotAxis::kRunTime;
  std::vector<SeriesSource> sources;  // one per spec.series
};

// rollout.mp4's trials: trial k's frames run from video_start_s for frames/fps seconds and show
// its time t at video time video_start_s + t * time_scale; on a run-time axis it starts at
// run_start_s.
struct VideoTrial {
  int trial = 0;
  double video_start_s = 0, video_end_s = 0, run_start_s = 0, duration_s = 0;
};
struct VideoTimeline {
  bool has_video = false;
  double fps = 30, time_scale = 1;
  std::vector<VideoTrial> trials;
};

// How many points a plot keeps: a time plot is cut into `buckets` equal spans of x (fewer when it
// has many series: at most ~max_points distinct x in all), each keeping its first point and every
// series' lowest and highest, so peaks and steps survive; every series then has its value at each
// kept x (a log column exactly its logged value, a computed series the straight line between its
// points; null where a series has no point there). Other plots keep every k-th point of a series
// and its last, at most max_points.
struct Decimation {
  int buckets = 1000;
  int max_points = 6000;
};

// {"format", "video": {...}, "plots": [...]}; trials numbered 1, 2, ... as log.csv's `trial` column
// (SeriesSource and VideoTrial count from 0); numbers rounded to 9 (x) and 7 (y) significant
// digits, non-finite ones as null; a log-y plot holds |y| (zeros as null), as its PNG draws it.
nlohmann::json plotData(const std::vector<InteractivePlot>& plots, const VideoTimeline& video,
                        const Decimation& decimation = {});

}  // namespace robosim::render
