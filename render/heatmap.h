// A value over a grid of two parameters as a PNG heatmap (PLplot): one coloured cell per grid point,
// a colour bar with the value's scale; cells without a finite value left blank. For a sweep's
// value over two swept keys (tools/sweep --plot) and its pass/fail map.
#pragma once

#include <string>
#include <vector>

namespace robosim::render {

struct HeatmapSpec {
  std::string title;
  std::string xlabel, ylabel;  // the two keys, with units where they have one
  std::string value_label;     // the colour bar's
  std::vector<double> x, y;    // the grid's values along each axis, ascending (nx, ny)
  std::vector<double> z;       // (nx x ny), z[i * ny + j] at (x[i], y[j]); NaN: no value
  // A second field over the same grid (nx x ny, like z) whose zero level is drawn over the cells as a
  // black line, labelled `boundary_label`: a closed-form boundary against what the runs found.
  std::vector<double> boundary;
  std::string boundary_label;
  // Two colours only, for a yes/no map: z = 1 green ("pass"), 0 red ("fail").
  bool pass_fail = false;
  int width = 960, height = 720;
};

// Throws std::invalid_argument for sizes that do not match, std::runtime_error if the file cannot be written.
void writeHeatmap(const std::string& path, const HeatmapSpec& spec);

}  // namespace robosim::render
