#include "render/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <type_traits>

#include <plplot/plplot.h>

#include "render/plplot_page.h"

namespace robosim::render {

namespace {
// cmap0 on a white page: 0 background, 1 axes/text, then series colours.
const int kPalette[][3] = {{255, 255, 255}, {0, 0, 0},     {31, 119, 180}, {214, 39, 40},
                           {44, 160, 44},   {255, 127, 14}, {148, 103, 189}, {127, 127, 127}};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);
constexpr int kFirstSeriesColour = 2;

// The legend's height as a fraction of the plot's: one line per labelled series.
double legendHeight(const PlotSpec& spec) {
  int labelled = 0;
  for (const auto& s : spec.series) labelled += !s.label.empty();
  return std::min(0.9, 0.08 * labelled + 0.06);
}

// The inside corner of the plot whose legend-sized box the data does not cross; -1 when every
// corner is crossed (the caller then puts the legend outside the axes, right of them: the data keeps
// the whole frame, and no axis is stretched to make room).
PLINT legendCorner(const PlotSpec& spec, double xmin, double xmax, double ymin, double ymax) {
  const PLINT corners[4] = {PL_POSITION_TOP | PL_POSITION_RIGHT, PL_POSITION_BOTTOM | PL_POSITION_RIGHT,
                            PL_POSITION_TOP | PL_POSITION_LEFT, PL_POSITION_BOTTOM | PL_POSITION_LEFT};
  const double box_h = legendHeight(spec);
  long hits[4] = {0, 0, 0, 0};
  for (const auto& s : spec.series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      const double u = (s.x[i] - xmin) / (xmax - xmin), v = (s.y[i] - ymin) / (ymax - ymin);
      const bool right = u > 0.55, left = u < 0.45, top = v > 1 - box_h, bottom = v < box_h;
      hits[0] += right && top;
      hits[1] += right && bottom;
      hits[2] += left && top;
      hits[3] += left && bottom;
    }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (hits[i] < hits[best]) best = i;
  }
  return hits[best] == 0 ? corners[best] : -1;
}

// The axes' ranges and the legend's place of a spec whose y is already log10 |y| on a log axis.
LinePlotFrame frameOf(const PlotSpec& spec) {
  LinePlotFrame f;
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const auto& s : spec.series) {
    if (s.x.size() != s.y.size()) throw std::invalid_argument("plot series '" + s.label + "': |x| != |y|");
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  }
  // Nothing finite to draw (an undefined estimate, a log axis of zeros): the frame, its title and
  // legend, and a label saying so; not an error, the run is valid.
  const bool no_data = !(xmax >= xmin);
  f.no_data = no_data;
  if (no_data) {
    xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    // The x range of the points there are (a time axis keeps its span), if any is finite.
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& s : spec.series) {
      for (double x : s.x) {
        if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
      }
    }
    if (hi > lo) xmin = lo, xmax = hi;
  }
  if (xmax == xmin) xmax = xmin + 1;
  const double pad = (ymax > ymin ? 0.06 * (ymax - ymin) : std::max(1e-9, 0.1 * std::abs(ymax)) + 1e-9);
  ymin -= pad;
  ymax += pad;
  // The legend goes into a corner free of data, or outside the axes (right of them).
  f.corner = legendCorner(spec, xmin, xmax, ymin, ymax);
  f.legend_outside = f.corner < 0;
  if (f.legend_outside) f.corner = PL_POSITION_RIGHT | PL_POSITION_OUTSIDE;  // centred beside the right axis
  f.xmin = xmin, f.xmax = xmax, f.ymin = ymin, f.ymax = ymax;
  return f;
}

PlotSpec withLogApplied(const PlotSpec& in) {
  // A logarithmic axis plots log10 |y|; PLplot labels it in decades.
  PlotSpec spec = in;
  if (spec.log_y) {
    for (auto& s : spec.series) {
      for (double& y : s.y) y = std::abs(y) > 0 ? std::log10(std::abs(y)) : NAN;
    }
  }
  return spec;
}

}  // namespace

LinePlotFrame linePlotFrame(const PlotSpec& spec) { return frameOf(withLogApplied(spec)); }

std::string seriesColour(int slot) {
  const int* c = kPalette[kFirstSeriesColour + std::abs(slot) % (kPaletteSize - kFirstSeriesColour)];
  char hex[8];
  std::snprintf(hex, sizeof(hex), "#%02x%02x%02x", c[0], c[1], c[2]);
  return hex;
}

void writeLinePlot(const std::string& path, const PlotSpec& in) {
  if (in.series.empty()) throw std::invalid_argument("plot " + path + " has no series");
  const PlotSpec spec = withLogApplied(in);
  const LinePlotFrame frame = frameOf(spec);
  const double xmin = frame.xmin, xmax = frame.xmax, ymin = frame.ymin, ymax = frame.ymax;
  const bool no_data = frame.no_data, outside = frame.legend_outside;
  const PLINT corner = frame.corner;

  // Drawn by cairo into memory, then written by writePng: PLplot's file drivers do not report a
  // failed write (a full disk leaves a cut file and no message).
  std::vector<unsigned char> rgba;
  // Draws the page with the axes' right edge at `right` (of the page's width); returns where the
  // legend's right edge fell (of the page's width).
  const auto draw = [&](double right) -> double {
    rgba.assign(static_cast<size_t>(spec.width) * spec.height * 4, 255);
    PLINT stream;
    plmkstrm(&stream);
    plsdev("memcairo");
    plsmema(spec.width, spec.height, rgba.data());
    plscmap0n(kPaletteSize);
    for (int i = 0; i < kPaletteSize; ++i) plscol0(i, kPalette[i][0], kPalette[i][1], kPalette[i][2]);
    plinit();
    pladv(0);
    plvpor(0.14, right, 0.11, 0.91);
    plwind(xmin, xmax, ymin, ymax);
    plcol0(7);
    plwidth(0.5);
    pllsty(2);
    plbox("g", 0, 0, spec.log_y ? "gl" : "g", 0, 0);  // light grid first, axes on top
    pllsty(1);
    plcol0(1);
    plwidth(1.0);
    // Linear y labels written in full by a label function ("%.4g"): PLplot's own put a common
    // "(x10^k)" above the axis, outside the viewport, where it is cut off.
    // A tick within 1e-9 of the axis span from zero is zero (the tick positions carry rounding).
    double y_span = ymax - ymin;
    plslabelfunc(
        [](PLINT, PLFLT value, char* label, PLINT length, PLPointer span) {
          const double zero = 1e-9 * *static_cast<const double*>(span);
          std::snprintf(label, static_cast<size_t>(length), "%.4g", std::abs(value) <= zero ? 0.0 : value);
        },
        &y_span);
    plbox("bcnst", 0, 0, spec.log_y ? "bcnstvl" : "bcnstvo", 0, 0);
    plslabelfunc(nullptr, nullptr);
    // The y label further out than pllab puts it: tick labels written in full ("1.5e-13") are wide.
    pllab(plplotText(spec.xlabel).c_str(), "", plplotText(spec.title).c_str());
    plmtex("l", 6.5, 0.5, 0.5, plplotText(spec.ylabel).c_str());
    if (no_data) plptex(0.5 * (xmin + xmax), 0.5 * (ymin + ymax), 1, 0, 0.5, "no finite data");

    const int n = static_cast<int>(spec.series.size());
    std::vector<PLINT> opts(n, PL_LEGEND_LINE), colours(n), styles(n), text_colours(n, 1), dot_numbers(n, 4);
    std::vector<PLFLT> widths(n, 2.0), dot_scales(n, 1.0);
    std::vector<const char*> dot_symbols(n, "•");
    std::vector<std::string> labels(n);
    std::vector<const char*> label_ptrs(n);
    for (int i = 0; i < n; ++i) {
      const auto& s = spec.series[i];
      const int slot = s.colour >= 0 ? s.colour : i;
      colours[i] = kFirstSeriesColour + slot % (kPaletteSize - kFirstSeriesColour);
      styles[i] = s.style == PlotSeries::Style::kDashed ? 3 : s.style == PlotSeries::Style::kDotted ? 2 : 1;
      plcol0(colours[i]);
      labels[i] = plplotText(s.label);
      label_ptrs[i] = labels[i].c_str();
      if (s.style == PlotSeries::Style::kDotted || s.style == PlotSeries::Style::kPoints) {
        // A dotted curve: a dot every 1/150 of the x range, the same dots in the legend; points: every one.
        const double spacing = s.style == PlotSeries::Style::kDotted ? (xmax - xmin) / 150 : 0;
        opts[i] = PL_LEGEND_SYMBOL;
        std::vector<PLFLT> dx, dy;
        double last = -INFINITY;
        for (size_t k = 0; k < s.x.size(); ++k) {
          if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k]) || s.x[k] - last < spacing) continue;
          dx.push_back(s.x[k]);
          dy.push_back(s.y[k]);
          last = s.x[k];
        }
        if (!dx.empty()) plstring(static_cast<PLINT>(dx.size()), dx.data(), dy.data(), "•");
        continue;
      }
      pllsty(styles[i]);
      plwidth(widths[i]);
      // Draw the finite runs of points (a log axis leaves zeros out).
      size_t k = 0;
      while (k < s.x.size()) {
        while (k < s.x.size() && !(std::isfinite(s.x[k]) && std::isfinite(s.y[k]))) ++k;
        size_t e = k;
        while (e < s.x.size() && std::isfinite(s.x[e]) && std::isfinite(s.y[e])) ++e;
        if (e > k) plline(static_cast<PLINT>(e - k), s.x.data() + k, s.y.data() + k);
        k = e;
      }
    }
    pllsty(1);
    // Only labelled series enter the legend (an unlabelled one shares a labelled one's style).
    std::vector<int> shown;
    for (int i = 0; i < n; ++i) {
      if (!spec.series[i].label.empty()) shown.push_back(i);
    }
    const auto pick = [&shown](const auto& v) {
      std::remove_const_t<std::remove_reference_t<decltype(v)>> out;
      for (int i : shown) out.push_back(v[i]);
      return out;
    };
    auto l_opts = pick(opts), l_colours = pick(colours), l_styles = pick(styles), l_text = pick(text_colours),
         l_dot_numbers = pick(dot_numbers);
    auto l_widths = pick(widths), l_dot_scales = pick(dot_scales);
    auto l_symbols = pick(dot_symbols), l_labels = pick(label_ptrs);
    PLFLT legend_w = 0, legend_h = 0;
    if (!shown.empty()) {
      pllegend(&legend_w, &legend_h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, outside ? corner : corner | PL_POSITION_INSIDE,
               outside ? 0.01 : 0.02, outside ? 0.0 : 0.02,
               0.08, 0, 1, 1, 0, 0, static_cast<PLINT>(shown.size()), l_opts.data(), 1.0, 0.9, 1.8, 0.0, l_text.data(),
               l_labels.data(), nullptr, nullptr, nullptr, nullptr, l_colours.data(), l_styles.data(), l_widths.data(),
               l_colours.data(), l_dot_scales.data(), l_dot_numbers.data(), l_symbols.data());
    }
    plend1();
    // pllegend's width is in units of the viewport's; the legend starts 0.01 of it right of the axes.
    return right + (0.01 + legend_w) * (right - 0.14);
  };
  // Outside, the axes give up the legend's width: drawn once with a guess, then again with the
  // axes narrowed by what the legend measured (a cheap page: PLplot into memory).
  if (outside) {
    const double right = 0.80, reached = draw(right);
    draw(std::max(0.45, right - (reached - 0.985)));
  } else {
    draw(0.96);
  }
  writePlplotPage(path, rgba, spec.width, spec.height);
}

}  // namespace robosim::render
