// A scenario's plot requests resolved against its run: the PNGs under plots/ and their data for the
// report's interactive charts (plots/plot_data.json), from the same series.
#pragma once

#include <string>
#include <vector>

#include "render/plot_data.h"
#include "render/run_renderer.h"
#include "scenarios/run.h"
#include "scenarios/visuals.h"

namespace robosim::render {

// Every plot of `v` with its series' points and their sources. A plot whose x label's unit is
// "[s]" is a time plot: against the time within a trial when a series is per trial or of one trial,
// else against the run's time (trials one after another); any other plot's x is its own.
std::vector<InteractivePlot> resolvePlots(const scenarios::Run& run, const scenarios::Visuals& v);

// Where each trial lies in rollout.mp4 as writeVideo draws it (has_video: o.mp4).
VideoTimeline videoTimeline(const scenarios::Run& run, const RunRenderOptions& o);

// Writes plots/*.png and plots/plot_data.json into dir (nothing for a run of fewer than two rows or
// without plots); appends each file written to `written`. Throws std::runtime_error naming the file.
void writePlots(const scenarios::Run& run, const scenarios::Visuals& v, const RunRenderOptions& o,
                const std::string& dir, std::vector<std::string>& written);

}  // namespace robosim::render
