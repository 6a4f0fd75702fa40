// A scenario's plots resolved against its run (render/run_plots.h): each series' source and axis,
// as the report's interactive plots use them, and the video timeline of its trials.
#include <map>
#include <string>

#include <gtest/gtest.h>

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

  EXPECT_EQ(by_file["path.png"]->axis, PlotAxis::kOther);  // y against x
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
