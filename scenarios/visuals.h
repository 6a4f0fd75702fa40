// What a scenario asks to be drawn: overlays in the 3D scene, the HUD and the time plots.
// Pure data; the render layer draws it.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace robosim::scenarios {

// A polyline drawn in the scene (e.g. the desired path), world coordinates.
struct Line {
  std::vector<Eigen::Vector3d> points_W;
  std::array<float, 4> rgba{0.1f, 0.65f, 0.2f, 1.0f};
  double width_m = 0.03;
};

struct HudItem {
  std::string label;   // with unit, e.g. "e_t [m]"
  std::string column;  // logged column shown at each frame
};

enum class View { kTopDown, kOblique, kFront, kObliqueLeft };  // kObliqueLeft: from front-left

// One curve of a plot: a logged column against the log's time (per_trial: one curve per
// trial, against the time within it; trial >= 0: that trial only, against the time within it), or
// explicit x/y data when column is empty (trial >= 0 then says the x are that trial's times), or,
// with x_column, a path: the logged column against x_column (of trial >= 0, or of the whole run),
// each point at a known time (the report's plot marks where the video is on it).
struct PlotSeries {
  enum class Style { kMeasured, kDesired, kClosedForm };  // solid, dashed, dotted (DESIGN.md)
  std::string label;
  std::string column;
  Style style = Style::kMeasured;
  int colour = -1;  // palette slot (blue, red, green, orange, purple, grey); -1 = by order
  bool per_trial = false;
  std::vector<double> x, y;
  int trial = -1;
  std::string x_column;
};

// The styles by name, for short plot declarations.
constexpr PlotSeries::Style kMeasured = PlotSeries::Style::kMeasured;
constexpr PlotSeries::Style kDesired = PlotSeries::Style::kDesired;
constexpr PlotSeries::Style kClosedForm = PlotSeries::Style::kClosedForm;

struct PlotRequest {
  std::string file;    // under plots/, e.g. "task_error.png"
  std::string title;
  std::string ylabel;  // with unit
  std::vector<PlotSeries> series;
  std::string xlabel = "t [s]";
  bool log_y = false;  // logarithmic y axis (|y| is plotted)
};

// A segment drawn at every frame from a logged point along a logged direction (e.g. the axes of a
// task frame moving with the reference): columns x, y, z ("" = 0).
struct MovingSegment {
  std::array<std::string, 3> origin, direction;
  double length_m = 0.1;
  std::array<float, 4> rgba{0.1f, 0.3f, 0.9f, 1.0f};
  double width_m = 0.01;
  double lift_m = 0;  // drawn this far above the logged point (+z), clear of the links
};

struct Visuals {
  std::vector<Line> lines;
  std::string trace;  // a traced plant frame (Plan::traced): its path is drawn in red
  double trace_window_s = 0;
  double trace_width_m = 0.025;   // of the trace line
  double marker_radius_m = 0.06;  // of the moving marker  // > 0: only the last trace_window_s of the path (a fast, repetitive motion)
  std::vector<std::string> keep_in_view;  // traced plant frames whose paths the camera keeps in view
  // Columns (x, y, z; "" = 0) of a moving marker, e.g. the reference point p_d(t).
  std::array<std::string, 3> marker_columns;
  std::vector<MovingSegment> segments;
  std::vector<HudItem> hud;
  std::vector<Eigen::Vector3d> frame_points;  // the camera keeps these (and the trace) in view
  View view = View::kOblique;
  double azimuth_deg = NAN;  // an oblique view's camera heading [deg] (MuJoCo's azimuth); NaN: the view's own
  std::vector<PlotRequest> plots;
};

// An arrow from tail_W to tip_W: the shaft and two head strokes, head_m back along it and
// half_width_m to either side along the unit vector side_W.
inline std::vector<Line> arrow(const Eigen::Vector3d& tail_W, const Eigen::Vector3d& tip_W, const Eigen::Vector3d& side_W,
                               double head_m, double half_width_m, std::array<float, 4> rgba, double width_m) {
  const Eigen::Vector3d u = (tip_W - tail_W).normalized();
  return {{{tail_W, tip_W}, rgba, width_m},
          {{tip_W, tip_W - head_m * u - half_width_m * side_W}, rgba, width_m},
          {{tip_W, tip_W - head_m * u + half_width_m * side_W}, rgba, width_m}};
}

// A downward arrow (gravity) from top_W, in the x-z plane.
inline std::vector<Line> downArrow(const Eigen::Vector3d& top_W, double length_m, double width_m) {
  return arrow(top_W, top_W - Eigen::Vector3d(0, 0, length_m), Eigen::Vector3d::UnitX(), length_m / 8, length_m / 12,
               {0.2f, 0.2f, 0.2f, 1}, width_m);
}

}  // namespace robosim::scenarios
