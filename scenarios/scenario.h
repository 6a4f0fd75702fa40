// What a scenario binary provides to the shared runner (runner.h): parameters, setup,
// the rollout, its named values and checks, and what to draw.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include "render/scene_renderer.h"
#include "scenarios/check.h"
#include "scenarios/params.h"
#include "sim/recorder.h"

namespace robosim::scenarios {

struct RunSettings {
  double duration_s = 0;
  double dt_s = 0;
  bool quiet = false;
};

struct PlotRequest {
  std::string file;    // under plots/, e.g. "task_error.png"
  std::string title;
  std::string ylabel;  // with unit
  struct Series {
    std::string label, column;
    bool dashed = false;
    int colour = -1;  // render::PlotSeries::colour
  };
  std::vector<Series> series;
};

struct Visuals {
  const mjModel* model = nullptr;          // the plant, as simulated
  std::vector<render::Polyline> static_lines;  // e.g. the desired path
  std::array<std::string, 3> trace_columns;    // traced point (x, y, z) columns; z may be ""
  std::array<float, 4> trace_rgba{0.85f, 0.1f, 0.1f, 1.0f};
  std::vector<std::pair<std::string, std::string>> hud;  // (label, column)
  std::vector<Eigen::Vector3d> frame_points;  // camera keeps these in view (trace added)
  bool top_down = true;
  std::vector<PlotRequest> plots;
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;  // one paragraph for --help
  virtual std::vector<ParamSpec> params() const = 0;
  virtual double defaultDuration() const = 0;
  virtual double defaultDt() const { return 1e-3; }

  // Builds the plant, controller and simulation. Throws ParamError, sim::ModelError,
  // sim::TrajectoryError or std::invalid_argument for bad input (exit code 2).
  virtual void setup(const ParamSet& params, const RunSettings& settings) = 0;
  // Runs to the duration, recording log(). Throws sim::SimulationError (exit code 3);
  // the rows recorded so far stay in log().
  virtual void simulate(const RunSettings& settings) = 0;

  virtual const sim::Recorder& log() const = 0;
  virtual std::vector<std::string> qColumns() const = 0;
  virtual std::vector<std::string> qdColumns() const = 0;
  virtual std::string modelPath() const = 0;
  virtual std::string controllerName() const = 0;

  // Named values (SCENARIOS.md) and checks of a completed run.
  virtual void evaluate(nlohmann::json& values, std::vector<Check>& checks) = 0;
  virtual Visuals visuals() const = 0;
};

}  // namespace robosim::scenarios
