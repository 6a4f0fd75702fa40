#include "render/heatmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <plplot/plplot.h>

#include "render/plplot_page.h"

namespace robosim::render {

namespace {

// The cell edges of an axis: halfway between its values, half a step beyond the ends.
std::vector<double> edges(const std::vector<double>& v) {
  std::vector<double> e(v.size() + 1);
  for (size_t i = 1; i < v.size(); ++i) e[i] = 0.5 * (v[i - 1] + v[i]);
  const double first = v.size() > 1 ? v[1] - v[0] : 1, last = v.size() > 1 ? v[v.size() - 1] - v[v.size() - 2] : 1;
  e.front() = v.front() - 0.5 * first;
  e.back() = v.back() + 0.5 * last;
  return e;
}

}  // namespace

void writeHeatmap(const std::string& path, const HeatmapSpec& spec) {
  const size_t nx = spec.x.size(), ny = spec.y.size();
  if (nx == 0 || ny == 0 || spec.z.size() != nx * ny) throw std::invalid_argument("heatmap " + path + ": z must have nx x ny values");
  double zmin = INFINITY, zmax = -INFINITY;
  for (double v : spec.z) {
    if (std::isfinite(v)) zmin = std::min(zmin, v), zmax = std::max(zmax, v);
  }
  if (spec.pass_fail) zmin = 0, zmax = 1;
  if (!(zmax >= zmin)) zmin = 0, zmax = 1;  // nothing finite: an empty frame
  if (zmax == zmin) zmax = zmin + 1;
  const std::vector<double> ex = edges(spec.x), ey = edges(spec.y);

  std::vector<unsigned char> rgba(static_cast<size_t>(spec.width) * spec.height * 4, 255);
  PLINT stream;
  plmkstrm(&stream);
  plsdev("memcairo");
  plsmema(spec.width, spec.height, rgba.data());
  plscol0(0, 255, 255, 255);
  plscol0(1, 0, 0, 0);
  if (spec.pass_fail) {
    // Red (0) to green (1).
    PLFLT pos[2] = {0, 1}, r[2] = {0.84, 0.17}, g[2] = {0.15, 0.63}, b[2] = {0.16, 0.17};
    plscmap1n(2);
    plscmap1l(1, 2, pos, r, g, b, nullptr);
  } else {
    // Dark blue through teal to yellow (a perceptually ordered scale).
    PLFLT pos[5] = {0, 0.25, 0.5, 0.75, 1}, r[5] = {0.27, 0.23, 0.13, 0.37, 0.99}, g[5] = {0.00, 0.32, 0.57, 0.79, 0.91},
          b[5] = {0.33, 0.55, 0.55, 0.38, 0.14};
    plscmap1n(256);
    plscmap1l(1, 5, pos, r, g, b, nullptr);
  }
  plinit();
  pladv(0);
  plvpor(0.12, 0.80, 0.12, 0.90);
  plwind(ex.front(), ex.back(), ey.front(), ey.back());
  // Each cell a filled rectangle of its value's colour.
  for (size_t i = 0; i < nx; ++i) {
    for (size_t j = 0; j < ny; ++j) {
      const double v = spec.z[i * ny + j];
      if (!std::isfinite(v)) continue;
      plcol1(std::clamp((v - zmin) / (zmax - zmin), 0.0, 1.0));
      PLFLT cx[4] = {ex[i], ex[i + 1], ex[i + 1], ex[i]}, cy[4] = {ey[j], ey[j], ey[j + 1], ey[j + 1]};
      plfill(4, cx, cy);
    }
  }
  plcol0(1);
  if (!spec.boundary.empty()) {
    if (spec.boundary.size() != nx * ny) throw std::invalid_argument("heatmap " + path + ": the boundary must have nx x ny values");
    if (nx >= 2 && ny >= 2) {
      // The zero level of the boundary field, through the cells' centres (PLplot's contouring).
      std::vector<PLFLT> xs(spec.x), ys(spec.y);
      std::vector<std::vector<PLFLT>> rows(nx, std::vector<PLFLT>(ny));
      std::vector<PLFLT*> f(nx);
      for (size_t i = 0; i < nx; ++i) {
        for (size_t j = 0; j < ny; ++j) rows[i][j] = spec.boundary[i * ny + j];
        f[i] = rows[i].data();
      }
      PLcGrid grid{xs.data(), ys.data(), nullptr, static_cast<PLINT>(nx), static_cast<PLINT>(ny), 0};
      PLFLT level[1] = {0};
      plwidth(3.0);
      plcont(f.data(), static_cast<PLINT>(nx), static_cast<PLINT>(ny), 1, static_cast<PLINT>(nx), 1, static_cast<PLINT>(ny),
             level, 1, pltr1, &grid);
      plwidth(1.0);
      if (!spec.boundary_label.empty()) plmtex("t", 0.6, 0.5, 0.5, plplotText("black: " + spec.boundary_label).c_str());
    }
  }
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  pllab(plplotText(spec.xlabel).c_str(), plplotText(spec.ylabel).c_str(), "");
  plmtex("t", 2.2, 0.5, 0.5, plplotText(spec.title).c_str());
  // The colour bar: the value's scale (or pass / fail).
  PLFLT bar_w = 0, bar_h = 0;
  const char* labels[1] = {nullptr};
  std::string value_label = plplotText(spec.value_label);
  labels[0] = value_label.c_str();
  PLINT label_opts[1] = {PL_COLORBAR_LABEL_RIGHT};
  const char* axis_opts[1] = {spec.pass_fail ? "" : "bcvtm"};
  PLFLT ticks[1] = {0};
  PLINT sub_ticks[1] = {0};
  PLINT n_values[1] = {spec.pass_fail ? 2 : 64};
  std::vector<PLFLT> values(n_values[0]);
  for (int k = 0; k < n_values[0]; ++k) values[k] = zmin + (zmax - zmin) * k / (n_values[0] - 1);
  const PLFLT* value_ptrs[1] = {values.data()};
  plcolorbar(&bar_w, &bar_h, PL_COLORBAR_GRADIENT, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.03, 0, 0.04, 0.78, 0, 1, 1,
             0, 0, 0, 0, 1, label_opts, labels, 1, axis_opts, ticks, sub_ticks, n_values, value_ptrs);
  if (spec.pass_fail) {
    plmtex("rv", 3.2, 0.95, 0, "pass");
    plmtex("rv", 3.2, 0.05, 0, "fail");
  }
  plend1();
  writePlplotPage(path, rgba, spec.width, spec.height);
}

}  // namespace robosim::render
