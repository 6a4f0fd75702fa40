#include "render/plot_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace robosim::render {

using nlohmann::json;

namespace {

// v to `digits` significant digits, as the double nearest that decimal (so that JSON's shortest
// round-trip text prints at most those digits); non-finite as null.
json rounded(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  char text[40];
  std::snprintf(text, sizeof(text), "%.*g", digits, v);
  return std::strtod(text, nullptr);
}

const char* styleName(PlotSeries::Style s) {
  switch (s) {
    case PlotSeries::Style::kDashed: return "dashed";
    case PlotSeries::Style::kDotted: return "dotted";
    case PlotSeries::Style::kPoints: return "points";
    default: return "solid";
  }
}

const char* axisName(PlotAxis a) {
  switch (a) {
    case PlotAxis::kTrialTime: return "trial_time";
    case PlotAxis::kOther: return "other";
    default: return "run_time";
  }
}

// A log-y plot shows |y|; a zero has no place on it.
std::vector<double> shownY(const PlotSeries& s, bool log_y) {
  std::vector<double> y = s.y;
  if (log_y) {
    for (double& v : y) v = std::abs(v) > 0 ? std::abs(v) : NAN;
  }
  return y;
}

json seriesHead(const PlotSeries& s, const SeriesSource& src, int index) {
  json j;
  j["label"] = s.label;
  j["column"] = src.column.empty() ? json(nullptr) : json(src.column);
  j["trial"] = src.trial >= 0 ? json(src.trial + 1) : json(nullptr);  // 1, 2, ...: log.csv's trial
  j["unit"] = src.unit;
  j["style"] = styleName(s.style);
  j["colour"] = seriesColour(s.colour >= 0 ? s.colour : index);
  return j;
}

// y of series (x, y) at x: a logged column only where it has a point at exactly x (its logged
// value); a computed curve also between its points (the straight line its PNG draws).
double valueAt(const std::vector<double>& xs, const std::vector<double>& ys, bool sorted, bool interpolate, double x) {
  if (sorted) {
    const auto it = std::lower_bound(xs.begin(), xs.end(), x);
    const size_t i = static_cast<size_t>(it - xs.begin());
    if (it != xs.end() && *it == x) return ys[i];
    if (!interpolate || i == 0 || it == xs.end()) return NAN;
    const double x0 = xs[i - 1], x1 = xs[i];
    if (!(x1 > x0)) return NAN;
    return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - x0) / (x1 - x0);
  }
  for (size_t i = 0; i < xs.size(); ++i) {
    if (xs[i] == x) return ys[i];
  }
  return NAN;
}

json timePlot(const InteractivePlot& p, const Decimation& d) {
  const auto& series = p.spec.series;
  std::vector<std::vector<double>> ys;
  double xmin = INFINITY, xmax = -INFINITY;
  for (const auto& s : series) {
    ys.push_back(shownY(s, p.spec.log_y));
    for (double x : s.x) {
      if (std::isfinite(x)) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
    }
  }
  // Buckets of equal x span; fewer when there are many series, so that the kept x stay near max_points.
  const int n_series = static_cast<int>(series.size());
  const int buckets = std::clamp(d.max_points / (1 + 2 * std::max(1, n_series)), std::min(100, d.buckets), d.buckets);
  const double span = xmax > xmin ? xmax - xmin : 1;
  auto bucketOf = [&](double x) {
    return std::min(buckets - 1, std::max(0, static_cast<int>((x - xmin) / span * buckets)));
  };
  std::vector<double> kept;
  for (size_t k = 0; k < series.size(); ++k) {
    const auto& xs = series[k].x;
    const auto& y = ys[k];
    std::vector<long> first(buckets, -1), lo(buckets, -1), hi(buckets, -1);
    long last = -1;
    for (size_t i = 0; i < xs.size() && i < y.size(); ++i) {
      if (!std::isfinite(xs[i])) continue;
      const int b = bucketOf(xs[i]);
      if (first[b] < 0) first[b] = static_cast<long>(i);
      last = static_cast<long>(i);
      if (!std::isfinite(y[i])) continue;
      if (lo[b] < 0 || y[i] < y[lo[b]]) lo[b] = static_cast<long>(i);
      if (hi[b] < 0 || y[i] > y[hi[b]]) hi[b] = static_cast<long>(i);
    }
    for (int b = 0; b < buckets; ++b) {
      for (long i : {first[b], lo[b], hi[b]}) {
        if (i >= 0) kept.push_back(xs[i]);
      }
    }
    if (last >= 0) kept.push_back(xs[last]);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());

  json j;
  json x = json::array();
  for (double v : kept) x.push_back(rounded(v, 9));
  j["x"] = std::move(x);
  j["series"] = json::array();
  for (size_t k = 0; k < series.size(); ++k) {
    const auto& xs = series[k].x;
    const bool sorted = std::is_sorted(xs.begin(), xs.end());
    const bool computed = p.sources[k].column.empty();
    json s = seriesHead(series[k], p.sources[k], static_cast<int>(k));
    json y = json::array();
    for (double v : kept) y.push_back(rounded(valueAt(xs, ys[k], sorted, computed, v), 7));
    s["y"] = std::move(y);
    j["series"].push_back(std::move(s));
  }
  return j;
}

json otherPlot(const InteractivePlot& p, const Decimation& d) {
  json j;
  j["series"] = json::array();
  const size_t n_series = std::max<size_t>(1, p.spec.series.size());
  const size_t per_series = std::max<size_t>(500, static_cast<size_t>(d.max_points) / n_series);
  for (size_t k = 0; k < p.spec.series.size(); ++k) {
    const auto& s = p.spec.series[k];
    const std::vector<double> y = shownY(s, p.spec.log_y);
    const size_t n = std::min(s.x.size(), y.size());
    const size_t stride = std::max<size_t>(1, (n + per_series - 1) / per_series);
    json js = seriesHead(s, p.sources[k], static_cast<int>(k)), xs = json::array(), ys = json::array();
    // A path from the log: each kept point's time too (where the video is on it).
    const std::vector<double>& t = p.sources[k].t_s;
    const bool timed = t.size() >= n && n > 0;
    json ts = json::array();
    const auto keep = [&](size_t i) {
      xs.push_back(rounded(s.x[i], 9)), ys.push_back(rounded(y[i], 7));
      if (timed) ts.push_back(rounded(t[i], 9));
    };
    for (size_t i = 0; i < n; i += stride) keep(i);
    if (n > 0 && (n - 1) % stride != 0) keep(n - 1);
    js["x"] = std::move(xs);
    js["y"] = std::move(ys);
    if (timed) js["t"] = std::move(ts);
    j["series"].push_back(std::move(js));
  }
  return j;
}

}  // namespace

json plotData(const std::vector<InteractivePlot>& plots, const VideoTimeline& video, const Decimation& decimation) {
  json out;
  out["format"] = "robosim plot data 1";
  if (video.has_video) {
    json trials = json::array();
    for (const auto& t : video.trials) {
      trials.push_back({{"trial", t.trial + 1},
                        {"video_start_s", t.video_start_s},
                        {"video_end_s", t.video_end_s},
                        {"run_start_s", t.run_start_s},
                        {"duration_s", t.duration_s}});
    }
    out["video"] = {{"file", "rollout.mp4"}, {"fps", video.fps}, {"time_scale", video.time_scale}, {"trials", trials}};
  } else {
    out["video"] = nullptr;
  }
  out["plots"] = json::array();
  for (const auto& p : plots) {
    json j = p.axis == PlotAxis::kOther ? otherPlot(p, decimation) : timePlot(p, decimation);
    j["file"] = p.file;
    j["title"] = p.spec.title;
    j["xlabel"] = p.spec.xlabel;
    j["ylabel"] = p.spec.ylabel;
    j["log_y"] = p.spec.log_y;
    j["axis"] = axisName(p.axis);
    out["plots"].push_back(std::move(j));
  }
  return out;
}

}  // namespace robosim::render
