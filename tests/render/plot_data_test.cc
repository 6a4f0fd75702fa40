// The interactive plots' data (render/plot_data.h): decimated, but every kept value of a logged
// series is its value at that x, peaks and steps survive, and the page's sizes stay bounded.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "render/plot_data.h"

namespace robosim::render {
namespace {

using nlohmann::json;

// A time plot of one logged series y(x) on x = 0, dt, ..., (n-1) dt.
InteractivePlot timePlot(size_t n, const std::function<double(double)>& y, double dt = 1e-3) {
  InteractivePlot p;
  p.file = "a.png";
  p.spec.title = "a";
  p.spec.xlabel = "t [s]";
  p.spec.ylabel = "e [m]";
  PlotSeries s;
  s.label = "e";
  for (size_t i = 0; i < n; ++i) s.x.push_back(static_cast<double>(i) * dt), s.y.push_back(y(static_cast<double>(i) * dt));
  p.spec.series.push_back(s);
  p.sources.push_back({"e", -1, "m"});
  return p;
}

TEST(PlotData, ALongSeriesKeepsItsPeaksAndOnlyItsOwnValues) {
  // 100 000 rows with one spike between two samples of any coarse grid.
  const auto f = [](double t) { return std::sin(t) + (std::abs(t - 43.2171) < 5e-4 ? 7.0 : 0.0); };
  const InteractivePlot p = timePlot(100000, f);
  const json j = plotData({p}, {});
  const json& plot = j["plots"][0];
  ASSERT_EQ(plot["axis"], "run_time");
  const auto& x = plot["x"];
  const auto& y = plot["series"][0]["y"];
  ASSERT_EQ(x.size(), y.size());
  EXPECT_LE(x.size(), 3001u);  // 1000 buckets: first, lowest, highest (and the last point)
  EXPECT_GT(x.size(), 1000u);
  double top = -INFINITY;
  for (size_t i = 0; i < x.size(); ++i) {
    ASSERT_FALSE(y[i].is_null()) << "a logged series has its value at every kept x";
    const double xi = x[i].get<double>(), yi = y[i].get<double>();
    // The row the x stands for: its own value, to the 7 digits kept.
    const double want = f(std::round(xi / 1e-3) * 1e-3);
    EXPECT_NEAR(yi, want, 1e-6 * std::max(1.0, std::abs(want))) << "at x = " << xi;
    if (i > 0) EXPECT_GT(xi, x[i - 1].get<double>());
    top = std::max(top, yi);
  }
  EXPECT_NEAR(top, 7.0 + std::sin(43.217), 1e-3) << "the spike is kept";
  EXPECT_DOUBLE_EQ(x.back().get<double>(), 99.999) << "the last point is kept";
}

TEST(PlotData, AComputedSeriesIsTheLineBetweenItsPointsAndALogAxisHoldsMagnitudes) {
  InteractivePlot p = timePlot(1001, [](double t) { return t < 0.5 ? -1.0 : 0.0; });
  p.spec.log_y = true;
  PlotSeries line;  // a computed straight line from (0, 2) to (1, 4)
  line.label = "line";
  line.x = {0.0, 1.0};
  line.y = {2.0, 4.0};
  p.spec.series.push_back(line);
  p.sources.push_back({"", -1, "m"});
  const json j = plotData({p}, {});
  const json& plot = j["plots"][0];
  const auto& x = plot["x"];
  const auto& logged = plot["series"][0]["y"];
  const auto& computed = plot["series"][1]["y"];
  EXPECT_EQ(plot["series"][1]["column"], nullptr);
  EXPECT_EQ(plot["series"][0]["column"], "e");
  EXPECT_EQ(plot["series"][0]["unit"], "m");
  for (size_t i = 0; i < x.size(); ++i) {
    const double xi = x[i].get<double>();
    if (xi < 0.5 - 1e-9) {
      EXPECT_EQ(logged[i].get<double>(), 1.0) << "|y| on a log axis";
    } else if (xi > 0.5 + 1e-9) {
      EXPECT_TRUE(logged[i].is_null()) << "a zero has no place on a log axis";
    }
    EXPECT_NEAR(computed[i].get<double>(), 2.0 + 2.0 * xi, 1e-6);
  }
}

TEST(PlotData, ManySeriesShareFewerBucketsAndAnXyPlotKeepsItsOwnOrder) {
  InteractivePlot p = timePlot(20000, [](double t) { return std::sin(t); });
  for (int k = 1; k < 10; ++k) {
    PlotSeries s = p.spec.series[0];
    for (double& v : s.y) v += std::cos(k * v);
    p.spec.series.push_back(s);
    p.sources.push_back({"e" + std::to_string(k), -1, "m"});
  }
  InteractivePlot xy;
  xy.file = "path.png";
  xy.axis = PlotAxis::kOther;
  PlotSeries circle;
  for (int i = 0; i <= 20000; ++i) circle.x.push_back(std::cos(i * 1e-3)), circle.y.push_back(std::sin(i * 1e-3));
  xy.spec.series.push_back(circle);
  xy.sources.push_back({"", -1, "m"});
  const json j = plotData({p, xy}, {});
  EXPECT_LE(j["plots"][0]["x"].size(), 6000u + 10u * 2 + 1);
  const json& path = j["plots"][1];
  EXPECT_EQ(path["axis"], "other");
  EXPECT_FALSE(path.contains("x"));
  const auto& px = path["series"][0]["x"];
  EXPECT_LE(px.size(), 6001u);
  EXPECT_EQ(px.size(), path["series"][0]["y"].size());
  EXPECT_DOUBLE_EQ(px[0].get<double>(), 1.0);
  EXPECT_NEAR(px.back().get<double>(), std::cos(20.0), 1e-7) << "the last point is kept";
}

TEST(PlotData, TheVideoTimelineAndNonFiniteValues) {
  InteractivePlot p = timePlot(10, [](double t) { return t > 0.004 ? NAN : t; });
  VideoTimeline v;
  v.has_video = true;
  v.fps = 30;
  v.time_scale = 4;
  v.trials = {{0, 0.0, 2.0, 0.0, 0.5}, {1, 2.0, 4.0, 0.5, 0.5}};
  const json j = plotData({p}, v);
  ASSERT_TRUE(j["video"].is_object());
  EXPECT_EQ(j["video"]["time_scale"], 4.0);
  EXPECT_EQ(j["video"]["trials"][1]["video_start_s"], 2.0);
  EXPECT_EQ(j["video"]["trials"][1]["run_start_s"], 0.5);
  const auto& y = j["plots"][0]["series"][0]["y"];
  EXPECT_TRUE(y.back().is_null()) << "NaN is null in JSON";
  EXPECT_TRUE(plotData({p}, {})["video"].is_null());
}

}  // namespace
}  // namespace robosim::render
