// Line plots against time as PNG files, drawn by PLplot (pngcairo driver).
#pragma once

#include <string>
#include <vector>

namespace robosim::render {

struct PlotSeries {
  // kDotted: a curve drawn as dots spaced along x; kPoints: every point a dot (samples, a scatter).
  enum class Style { kSolid, kDashed, kDotted, kPoints };
  std::string label;
  std::vector<double> x, y;
  Style style = Style::kSolid;
  int colour = -1;  // palette index 0.. (blue, red, green, orange, purple, grey); -1 = by order
};

struct PlotSpec {
  std::string title;
  std::string xlabel;  // with unit, e.g. "t [s]"
  std::string ylabel;  // with unit
  std::vector<PlotSeries> series;
  bool log_y = false;  // logarithmic y axis: |y| is plotted, zeros are left out
  int width = 960, height = 600;
};

// The frame writeLinePlot draws: the axes' ranges (the data's, 6 % beyond each end of y; a log axis in
// decades, log10 |y|) and the legend's place: an inside corner the data does not cross
// (`corner`: PLplot's PL_POSITION_* bits), else outside, right of the axes — never headroom added to
// an axis, so the data fills the frame.
struct LinePlotFrame {
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  bool no_data = false;
  bool legend_outside = false;
  int corner = 0;
};
LinePlotFrame linePlotFrame(const PlotSpec& spec);

// A series' colour as "#rrggbb": palette slot `slot` (blue, red, green, orange, purple, grey, then
// round again), the colour writeLinePlot draws it in; the report's interactive plots use the same.
std::string seriesColour(int slot);

// Throws std::runtime_error if the plot cannot be written.
void writeLinePlot(const std::string& path, const PlotSpec& spec);

}  // namespace robosim::render
