// A completed (or failed) rollout and the queries a scenario evaluates it with: rows at a time,
// series, the final state, the models, and tolerances tied to the measured discretization error.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "core/mujoco_handles.h"
#include "scenarios/column.h"
#include "scenarios/params.h"
#include "scenarios/visuals.h"
#include "sim/recorder.h"
#include "sim/simulation.h"

namespace robosim::scenarios {

struct RunSettings {
  double duration_s = 1;  // of one trial
  double dt_s = 1e-3;
  sim::Integrator integrator = sim::Integrator::kRK4;
  sim::ControlTiming timing = sim::ControlTiming::kContinuous;
  double control_period_s = 0;  // 0: dt
  sim::VelocityRealization velocity = sim::VelocityRealization::kIdeal;
};

// One logged row (the state at the start of a step, or at the end of a trial).
class Refiner;

class Row {
 public:
  Row(const sim::Recorder& log, size_t index) : log_(&log), index_(index) {}
  double t() const;      // [s] within the trial
  int trial() const;     // 0-based
  size_t index() const { return index_; }
  // The value of a column; throws std::out_of_range naming it.
  double operator[](const std::string& column) const;
  // The value of a declared column (Plan::read), by its position.
  double operator[](const Column& column) const;
  Eigen::VectorXd get(const std::vector<std::string>& columns) const;

 private:
  const sim::Recorder* log_;
  size_t index_;
};

class Run {
 public:
  struct Tolerance {
    double tol;
    std::string how;  // appended to a check's source
  };

  const ParamSet& params() const { return *params_; }
  const RunSettings& settings() const { return settings_; }
  // RK4 with continuous control: the closed-loop ODE is integrated to fourth order, and closed
  // forms are met to round-off.
  bool exact() const;
  const sim::Recorder& log() const { return log_; }
  int trials() const { return trials_; }
  bool completed() const { return failure_.empty(); }
  const std::string& failure() const { return failure_; }
  const std::string& modelPath() const { return model_path_; }  // the plant file, as given
  const std::string& modelFile() const { return model_file_; }  // the plant file loaded, absolute
  // The exercise's own law ran (true), or another controller picked with --controller: a check
  // that only means something for the exercise's law is then not applicable, with its reason.
  bool exerciseController() const { return exercise_controller_; }
  const std::string& controllerName() const { return controller_name_; }
  const mjModel* plant() const { return plant_.get(); }
  const mjModel* controllerModel() const { return controller_model_ ? controller_model_.get() : plant_.get(); }
  const std::vector<std::string>& qColumns() const { return q_columns_; }
  const std::vector<std::string>& qdColumns() const { return qd_columns_; }
  // Units of the logged columns that have one.
  const std::map<std::string, std::string>& units() const { return units_; }

  bool empty() const { return log_.rows() == 0; }
  Row first(int trial = 0) const;
  Row last() const;                // the last logged row of the run
  Row lastOf(int trial) const;     // the last row of a trial
  // The row logged at t_s (within dt/2) in a trial, or nothing if the trial did not reach t_s.
  std::optional<Row> at(double t_s, int trial = 0) const;
  // A column over the whole run, or over one trial.
  std::vector<double> series(const std::string& column, int trial = -1) const;
  std::vector<double> series(const Column& column, int trial = -1) const;
  // Row range [begin, end) of a trial (empty if it never started).
  std::pair<size_t, size_t> rowsOf(int trial) const;

  // The tolerance for comparing a quantity of this run with its exact (closed-form) value:
  // exact_tol for an exact run; otherwise exact_tol plus twice the Richardson estimate of the
  // quantity's discretization error, from reruns at dt/2 and dt/4 (dt and control period halved)
  // with the convergence order observed between them.
  Tolerance tolerance(const std::function<Eigen::VectorXd(const Run&)>& quantity, double exact_tol) const;
  // The same run with dt and the control period divided by 2^level (simulated on first use).
  const Run* refined(int level) const;

 private:
  friend class Runner;
  std::vector<double> seriesAt(size_t column, int trial) const;  // the column at that position
  std::shared_ptr<const ParamSet> params_;
  RunSettings settings_;
  int trials_ = 1;
  std::string failure_;
  std::string model_path_, model_file_;
  bool exercise_controller_ = true;
  std::string controller_name_ = "none";
  core::ModelPtr plant_, controller_model_;
  sim::Recorder log_{{}};
  size_t trial_col_ = 0, t_col_ = 0;
  std::vector<std::string> q_columns_, qd_columns_;
  std::map<std::string, std::string> units_;
  std::shared_ptr<Refiner> refiner_;  // the reruns at dt/2, dt/4 (scenarios/refiner.h); null: none
  mutable std::map<int, std::unique_ptr<Run>> refined_;
};

// Calls f(row, m, d) for every logged row of the run with d = data of a copy m of `model` (its
// energy flag set, so mj_energyVel works) holding the row's q and q̇, after mj_fwdPosition and
// mj_fwdVelocity. f may run further MuJoCo stages on (m, d).
void replayStates(const Run& run, const mjModel* model, const std::function<void(const Row& row, mjModel* m, mjData* d)>& f);

// A logged column of one trial against the time within it (trial -1: the last trial), for a plot.
PlotSeries trialSeries(const Run& run, std::string label, const std::string& column, PlotSeries::Style style,
                       int colour, int trial = -1);

}  // namespace robosim::scenarios
