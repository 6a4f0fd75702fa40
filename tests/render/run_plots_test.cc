// A scenario's plots resolved against its run (render/run_plots.h): each series' source and axis,
// as the report's interactive plots use them, and the video timeline of its trials.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "render/plot_data.h"
#include "render/run_plots.h"
#include "scenarios/catalog.h"
#include "scenarios/runner.h"
#include "tests/support/simulated_default.h"

namespace robosim::render {
namespace {

TEST(RunPlots, EachPlotKnowsItsAxisAndEachSeriesItsColumnAndTrial) {
  const test::SimulatedDefault sim = test::simulateDefault("planar2r_circle");
  const scenarios::Runner& runner = *sim.runner;
  const scenarios::Run& run = runner.run();
  ASSERT_EQ(run.trials(), 3);
  const auto plots = resolvePlots(run, runner.visuals());
  std::map<std::string, const InteractivePlot*> by_file;
  for (const auto& p : plots) by_file[p.file] = &p;
  ASSERT_TRUE(by_file.count("task_error.png") && by_file.count("path.png") && by_file.count("matched_error.png"));

  const InteractivePlot& task = *by_file["task_error.png"];
  EXPECT_EQ(task.axis, PlotAxis::kTrialTime);
  ASSERT_EQ(task.sources.size(), task.spec.series.size());
  EXPECT_EQ(task.sources[0].column, "err_rx");
  EXPECT_EQ(task.sources[0].trial, 2);  // the offset start, the last trial
  EXPECT_EQ(task.sources[0].unit, "m");
  EXPECT_EQ(task.spec.series[0].y, run.series("err_rx", 2));
  EXPECT_EQ(task.spec.series[0].x, run.series("t", 2));

  // The path: ee_y against ee_x of the last trial, each point at its time within the trial; in
  // plot_data.json each kept point with its time (the report's dot where the video is).
  const InteractivePlot& path = *by_file["path.png"];
  EXPECT_EQ(path.axis, PlotAxis::kOther);  // y against x
  EXPECT_EQ(path.sources[0].column, "ee_y");
  EXPECT_EQ(path.sources[0].trial, 2);
  EXPECT_EQ(path.spec.series[0].x, run.series("ee_x", 2));
  EXPECT_EQ(path.spec.series[0].y, run.series("ee_y", 2));
  EXPECT_EQ(path.sources[0].t_s, run.series("t", 2));
  EXPECT_TRUE(path.sources[1].t_s.empty()) << "the circle is computed: its points have no time";
  const auto data = plotData({path}, VideoTimeline{});
  const auto& js = data["plots"][0]["series"][0];
  ASSERT_TRUE(js.contains("t"));
  ASSERT_EQ(js["t"].size(), js["x"].size());
  const auto t2 = run.series("t", 2), x2 = run.series("ee_x", 2);
  for (size_t i = 0; i < js["t"].size(); i += 97) {
    // The point kept at t is the log's row at t.
    const double t = js["t"][i];
    const size_t row = std::lower_bound(t2.begin(), t2.end(), t - 1e-9) - t2.begin();
    ASSERT_LT(row, t2.size());
    EXPECT_NEAR(double(js["x"][i]), x2[row], 1e-8 * std::max(1.0, std::abs(x2[row]))) << "t = " << t;
  }
  EXPECT_FALSE(data["plots"][0]["series"][1].contains("t"));
  const InteractivePlot& matched = *by_file["matched_error.png"];
  EXPECT_EQ(matched.axis, PlotAxis::kTrialTime);
  EXPECT_EQ(matched.sources[0].column, "");  // computed from the log, not a column of it
  EXPECT_EQ(matched.sources[0].trial, 0);
  EXPECT_EQ(matched.sources[1].trial, 1);

  RunRenderOptions o;
  o.mp4 = true;
  o.fps = 30;
  o.time_scale = 4;
  const VideoTimeline v = videoTimeline(run, o);
  ASSERT_EQ(v.trials.size(), 3u);
  const double trial_s = run.series("t", 0).back();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(v.trials[k].run_start_s, k * trial_s, 1e-12);
    EXPECT_NEAR(v.trials[k].video_end_s - v.trials[k].video_start_s, trial_s * 4, 1.0 / 30 + 1e-12);
    if (k > 0) EXPECT_EQ(v.trials[k].video_start_s, v.trials[k - 1].video_end_s);
  }
}

}  // namespace
}  // namespace robosim::render
