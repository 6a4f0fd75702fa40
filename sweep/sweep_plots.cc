#include "sweep/sweep_plots.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "render/heatmap.h"
#include "render/line_plot.h"
#include "report/atomic_file.h"

namespace robosim::sweep {

namespace fs = std::filesystem;

namespace {

// A file name from a value's name: p_half[0] -> p_half_0.
std::string fileStem(const std::string& name) {
  std::string s;
  for (char c : name) s += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  while (!s.empty() && s.back() == '_') s.pop_back();
  return s;
}

// A grid axis in ascending order, and where each of its values went.
struct Axis {
  std::vector<double> values;  // ascending
  std::vector<size_t> place;   // place[i]: the position of the grid's i-th value
};
Axis ascending(const std::vector<double>& v) {
  Axis a;
  std::vector<size_t> order(v.size());
  for (size_t i = 0; i < v.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t p, size_t q) { return v[p] < v[q]; });
  a.place.resize(v.size());
  for (size_t k = 0; k < order.size(); ++k) {
    a.values.push_back(v[order[k]]);
    a.place[order[k]] = k;
  }
  return a;
}

// z over (axis 0, axis 1) from a column in index order (the last grid axis varies fastest).
std::vector<double> overGrid(const Axis& ax, const Axis& ay, const std::vector<long>& indices, const std::vector<double>& column) {
  const size_t nx = ax.place.size(), ny = ay.place.size();
  std::vector<double> z(nx * ny, NAN);
  for (size_t k = 0; k < indices.size(); ++k) {
    const long i = indices[k];
    if (i < 0 || static_cast<size_t>(i) >= nx * ny) continue;
    z[ax.place[static_cast<size_t>(i) / ny] * ny + ay.place[static_cast<size_t>(i) % ny]] = column[k];
  }
  return z;
}

// 1 where a run completed and failed no check, 0 where it failed (checks, simulation, input).
std::vector<double> passed(const SweepTable& table) {
  const auto status = table.cells("status");
  std::vector<double> out;
  for (const auto& s : status) out.push_back(s == "ok" || s == "incomplete" ? 1.0 : 0.0);
  return out;
}

}  // namespace

Boundary parseBoundary(const std::string& text) {
  Boundary b;
  b.column = text;
  if (const size_t eq = text.find('='); eq != std::string::npos) {
    b.column = text.substr(0, eq);
    b.level_text = text.substr(eq + 1);
    if (const char* problem = core::numberProblem(b.level_text, b.level); problem || !std::isfinite(b.level)) {
      throw scenarios::ParamError("--boundary " + text + ": the level '" + b.level_text + "' " +
                                  (problem ? problem : "must be finite"));
    }
  }
  if (b.column.empty()) throw scenarios::ParamError("--boundary " + text + ": expected VALUE or VALUE=LEVEL");
  return b;
}

std::vector<std::string> writeSweepPlots(const SweepSpec& spec, const SweepTable& table, const std::vector<std::string>& values,
                                         const std::string& scenario, const std::string& dir, const std::string& boundary) {
  std::vector<std::string> written;
  const size_t keys = spec.grid.size() + spec.random.size();
  const bool one_key = keys == 1, grid2 = spec.grid.size() == 2 && spec.random.empty();
  if (!values.empty() && !one_key && !grid2) {
    throw scenarios::ParamError("--plot: a value is drawn against one swept key or over a grid of two (this sweep has " +
                                std::to_string(spec.grid.size()) + " grid and " + std::to_string(spec.random.size()) +
                                " random keys)");
  }
  if (!boundary.empty() && !grid2) {
    throw scenarios::ParamError("--boundary " + boundary + ": a boundary is drawn over a heatmap of two grid keys");
  }
  const Boundary b = boundary.empty() ? Boundary{} : parseBoundary(boundary);
  const std::string& boundary_column = b.column;
  std::vector<std::string> needed = values;
  if (!boundary.empty()) needed.push_back(boundary_column);
  for (size_t i = 0; i < needed.size(); ++i) {
    const std::string& v = needed[i];
    const std::vector<double> column = table.numbers(v);
    bool any = false;
    for (double x : column) any = any || std::isfinite(x);
    const std::string option = i < values.size() ? "--plot " + v : "--boundary " + boundary;  // the last: the boundary's
    if (!any) throw scenarios::ParamError(option + ": the sweep's table has no number in a column '" + v + "'");
  }
  // No link followed, nothing written outside the sweep's folder (report/atomic_file.h).
  report::requireRealFolder(fs::path(dir) / "plots");
  if (one_key) {
    const std::string key = sweptColumns(spec).front();
    const std::vector<double> x = table.numbers(key);
    const bool samples = !spec.random.empty();
    const auto plot = [&](const std::string& title, const std::string& ylabel, const std::vector<double>& y,
                          const std::string& file) {
      render::PlotSpec p;
      p.title = title;
      p.xlabel = key;
      p.ylabel = ylabel;
      // Random samples as dots, every one; a grid as a line in the order of the key.
      std::vector<size_t> order(x.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
      render::PlotSeries series{ylabel, {}, {}, samples ? render::PlotSeries::Style::kPoints : render::PlotSeries::Style::kSolid, 0};
      for (size_t i : order) {
        series.x.push_back(x[i]);
        series.y.push_back(y[i]);
      }
      p.series = {series};
      report::writeThroughTemporary(fs::path(dir) / file, [&](const std::string& at) { render::writeLinePlot(at, p); });
      written.push_back(file);
    };
    for (const std::string& v : values) {
      plot(v + " over " + key + " (" + scenario + ", " + std::to_string(x.size()) + " runs)", v, table.numbers(v),
           "plots/" + fileStem(v) + ".png");
    }
    plot("runs that passed every check (1) or failed (0) over " + key, "passed", passed(table), "plots/checks.png");
    return written;
  }
  if (!grid2) return written;
  const Axis ax = ascending(spec.grid[0].values), ay = ascending(spec.grid[1].values);
  const std::vector<long> indices = table.indices();
  render::HeatmapSpec base;
  base.x = ax.values;
  base.y = ay.values;
  base.xlabel = spec.grid[0].target.column();
  base.ylabel = spec.grid[1].target.column();
  if (!boundary.empty()) {
    std::vector<double> field = table.numbers(boundary_column);
    for (double& x : field) x -= b.level;
    base.boundary = overGrid(ax, ay, indices, field);
    base.boundary_label = boundary_column + " = " + b.level_text;
  }
  for (const std::string& v : values) {
    render::HeatmapSpec h = base;
    h.title = v + " over (" + base.xlabel + ", " + base.ylabel + ") (" + scenario + ")";
    h.value_label = v;
    h.z = overGrid(ax, ay, indices, table.numbers(v));
    const std::string file = "plots/" + fileStem(v) + ".png";
    report::writeThroughTemporary(fs::path(dir) / file, [&](const std::string& at) { render::writeHeatmap(at, h); });
    written.push_back(file);
  }
  render::HeatmapSpec checks = base;
  checks.title = "runs that passed every check (green) or failed (red) (" + scenario + ")";
  checks.value_label = "";
  checks.pass_fail = true;
  checks.z = overGrid(ax, ay, indices, passed(table));
  report::writeThroughTemporary(fs::path(dir) / "plots/checks.png", [&](const std::string& at) { render::writeHeatmap(at, checks); });
  written.push_back("plots/checks.png");
  return written;
}

}  // namespace robosim::sweep
