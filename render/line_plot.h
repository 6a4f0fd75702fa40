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

// Throws std::runtime_error if the plot cannot be written.
void writeLinePlot(const std::string& path, const PlotSpec& spec);

}  // namespace robosim::render
