#include "render/run_plots.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "render/line_plot.h"

namespace robosim::render {

namespace fs = std::filesystem;

namespace {

// "[s]" at the end of the x label: a time axis ("t [s]", "t (trials one after another) [s]").
bool isTimeLabel(const std::string& xlabel) {
  return xlabel.size() >= 3 && xlabel.compare(xlabel.size() - 3, 3, "[s]") == 0;
}

// The unit in a y label's one pair of brackets ("error [m]" -> "m"); "" for none or several.
std::string unitOfLabel(const std::string& ylabel) {
  const size_t open = ylabel.find('['), close = ylabel.rfind(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return "";
  if (ylabel.find('[', open + 1) != std::string::npos) return "";
  return ylabel.substr(open + 1, close - open - 1);
}

// The log's time over the whole run: trials one after another.
std::vector<double> runTime(const scenarios::Run& run) {
  std::vector<double> t = run.series("t");
  double offset = 0;
  for (int trial = 0; trial < run.trials() && run.trials() > 1; ++trial) {
    const auto [b, e] = run.rowsOf(trial);
    if (b == e) break;
    const double len = t[e - 1];
    for (size_t r = b; r < e; ++r) t[r] += offset;
    offset += len;
  }
  return t;
}

}  // namespace

std::vector<InteractivePlot> resolvePlots(const scenarios::Run& run, const scenarios::Visuals& v) {
  std::vector<InteractivePlot> out;
  if (run.log().rows() < 2) return out;
  const std::vector<double> t_run = runTime(run);
  const auto unitOf = [&](const std::string& column, const std::string& ylabel) {
    const auto it = run.units().find(column);
    return it != run.units().end() ? it->second : unitOfLabel(ylabel);
  };
  for (const auto& p : v.plots) {
    InteractivePlot ip;
    ip.file = p.file;
    PlotSpec& spec = ip.spec;
    spec.title = p.title;
    spec.xlabel = p.xlabel;
    spec.ylabel = p.ylabel;
    spec.log_y = p.log_y;
    bool within_trial = false;
    for (const auto& s : p.series) {
      using In = scenarios::PlotSeries::Style;
      using Out = PlotSeries::Style;
      const Out style = s.style == In::kDesired ? Out::kDashed : s.style == In::kClosedForm ? Out::kDotted : Out::kSolid;
      if (!s.x_column.empty() && !s.column.empty()) {
        const bool one = s.trial >= 0;
        spec.series.push_back({s.label, one ? run.series(s.x_column, s.trial) : run.series(s.x_column),
                               one ? run.series(s.column, s.trial) : run.series(s.column), style, s.colour});
        ip.sources.push_back({s.column, s.trial, unitOf(s.column, p.ylabel), one ? run.series("t", s.trial) : t_run});
      } else if (s.column.empty()) {
        spec.series.push_back({s.label, s.x, s.y, style, s.colour});
        ip.sources.push_back({"", s.trial, unitOfLabel(p.ylabel)});
        within_trial |= s.trial >= 0;
      } else if (s.per_trial) {
        for (int trial = 0; trial < run.trials(); ++trial) {
          if (run.rowsOf(trial).first == run.rowsOf(trial).second) break;
          spec.series.push_back({s.label + " " + std::to_string(trial + 1), run.series("t", trial),
                                 run.series(s.column, trial), style, s.colour >= 0 ? s.colour : trial});
          ip.sources.push_back({s.column, trial, unitOf(s.column, p.ylabel)});
        }
        within_trial = true;
      } else if (s.trial >= 0) {
        spec.series.push_back({s.label, run.series("t", s.trial), run.series(s.column, s.trial), style, s.colour});
        ip.sources.push_back({s.column, s.trial, unitOf(s.column, p.ylabel)});
        within_trial = true;
      } else {
        spec.series.push_back({s.label, t_run, run.series(s.column), style, s.colour});
        ip.sources.push_back({s.column, -1, unitOf(s.column, p.ylabel)});
      }
    }
    ip.axis = !isTimeLabel(p.xlabel) ? PlotAxis::kOther : within_trial ? PlotAxis::kTrialTime : PlotAxis::kRunTime;
    out.push_back(std::move(ip));
  }
  return out;
}

VideoTimeline videoTimeline(const scenarios::Run& run, const RunRenderOptions& o) {
  VideoTimeline v;
  v.has_video = o.mp4;
  v.fps = o.fps;
  v.time_scale = o.time_scale;
  const auto t = run.series("t");
  long frames = 0;
  double run_start = 0;
  for (int trial = 0; trial < run.trials(); ++trial) {
    const auto [b, e] = run.rowsOf(trial);
    if (b == e) break;
    const long n = videoFramesOfTrial(t[e - 1], o);
    v.trials.push_back({trial, static_cast<double>(frames) / o.fps, static_cast<double>(frames + n) / o.fps, run_start, t[e - 1]});
    frames += n;
    run_start += t[e - 1];
  }
  return v;
}

void writePlots(const scenarios::Run& run, const scenarios::Visuals& v, const RunRenderOptions& o,
                const std::string& dir, std::vector<std::string>& written) {
  if (run.log().rows() < 2 || v.plots.empty()) return;
  const fs::path d(dir);
  fs::create_directories(d / "plots");
  const std::vector<InteractivePlot> plots = resolvePlots(run, v);
  for (const auto& p : plots) {
    const std::string file = "plots/" + p.file;
    writeLinePlot((d / file).string(), p.spec);
    written.push_back(file);
  }
  const std::string file = "plots/plot_data.json";
  // With the system's reason ("No space left on device"), as every other output's failure says it.
  const std::string text = plotData(plots, videoTimeline(run, o)).dump() + '\n';
  FILE* f = std::fopen((d / file).c_str(), "wb");
  const bool written_whole = f && std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int error = errno;
  if (f && std::fclose(f) != 0 && written_whole) throw std::runtime_error("cannot write " + (d / file).string() + ": " + std::strerror(errno));
  if (!written_whole) throw std::runtime_error("cannot write " + (d / file).string() + ": " + std::strerror(error));
  written.push_back(file);
}

}  // namespace robosim::render
