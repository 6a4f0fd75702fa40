// Executes a scenario: adds the common parameters, loads the plant and controller model,
// applies the bindings to both, builds the plan and the simulation, runs the trials into the
// log, evaluates the values and checks, and assembles summary.json. Files and renders are the
// app's (app/cli.cc); nothing here draws.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/plugin_loader.h"
#include "core/controller.h"
#include "scenarios/run.h"
#include "scenarios/scenario.h"

namespace robosim::controllers {
struct ControllerFactory;
}  // namespace robosim::controllers

namespace robosim::scenarios {

using ScenarioFactory = std::function<std::unique_ptr<Scenario>()>;

// A stop request (setStopRequest) met while a rerun at dt/2 or dt/4 simulated, during the
// evaluation: the evaluation ends there.
struct StopRequested : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The scenario's parameters with the common ones around them: model, controller_model, q0, qd0
// first; integrator, timing, control_period (and velocity) last.
ParamSet makeParamSet(const Scenario& scenario);

// Which controller runs on the exercise, and its parameters beyond the exercise's values.
struct ControllerSelection {
  // A registered controller or a plug-in's file (--controller); empty: the exercise's own law.
  std::string name;
  // The --config file's controller section (key, value) and the file's path, then the
  // --controller-config file's pairs and its path, then --controller-set KEY=VALUE assignments,
  // applied in this order over the defaults (and the exercise's values).
  std::vector<std::pair<std::string, std::string>> config;
  std::string config_path;
  std::vector<std::pair<std::string, std::string>> controller_config;
  std::string controller_config_path;
  std::vector<std::string> sets;
  // A controller factory of an embedding program (the Python module's controllers), used in place
  // of `name`'s; `implements`: the registered law it re-implements ("" none), graded as a plug-in's
  // (core/plugin.h): as the exercise's own law, with its values, when that is the exercise's.
  std::shared_ptr<const controllers::ControllerFactory> factory;
  std::string implements;
};

// What a run may cost, set from the command line before prepare().
struct CostOptions {
  bool force = false;  // run above the step and log-size limits (the estimate is still computed)
  int log_every = 1;   // log.csv keeps every Nth step of a trial (and each trial's last row)
};

class Runner {
 public:
  // refine_level: dt and the control period divided by 2^level (the reruns of Run::tolerance,
  // which plan the same const scenario again).
  Runner(std::shared_ptr<const Scenario> scenario, const ParamSet& params, double duration_s, double dt_s,
         int refine_level = 0, ControllerSelection controller = {});
  Runner(const ScenarioFactory& factory, const ParamSet& params, double duration_s, double dt_s, int refine_level = 0,
         ControllerSelection controller = {})
      : Runner(std::shared_ptr<const Scenario>(factory()), params, duration_s, dt_s, refine_level, std::move(controller)) {}
  ~Runner();

  // Loads and binds the models, plans, configures the controller. Throws ParamError,
  // core::ModelError, core::ConfigError, core::TrajectoryError or std::invalid_argument for bad
  // input (exit code 2).
  void prepare();
  void setCostOptions(const CostOptions& o) { cost_ = o; }
  const CostOptions& costOptions() const { return cost_; }
  // Rows of log.csv: every log_every-th step of each trial and each trial's last row (all rows
  // stay in memory for the checks and plots).
  std::vector<bool> csvRows() const;
  // Estimated size of log.csv [bytes], with log_every applied.
  double estimatedLogBytes() const;
  // Runs every trial. A simulation failure ends the run and is kept in run().failure(); bad
  // configuration found while running (a command on a passive dof) throws core::ConfigError.
  void simulate();
  // Polled between steps: true stops the run there, kept as a failure naming `reason()`'s text.
  void setStopRequest(std::function<bool()> stop, std::function<std::string()> reason);
  bool interrupted() const { return interrupted_; }
  // A watchdog's stop of a simulation frozen between two steps (controllers/plugin_gate.h): the run
  // ends interrupted there, kept as a failure naming `reason` and the time of its last logged row.
  void markStoppedWhileFrozen(const std::string& reason);
  // The same for a run that cannot go on (its plug-in called exit()): a simulation failure there.
  void markFailedWhileFrozen(const std::string& reason);
  // A simulated rerun's Run, handed to the Refiner that made it (throws StopRequested if stopped).
  std::unique_ptr<Run> releaseRefinedRun();
  // The scenario's values and checks of a completed run.
  void evaluate(Report& report);
  Visuals visuals() const;

  const Run& run() const { return *run_; }
  const Scenario& scenario() const { return *scenario_; }
  const ScenarioInfo& info() const { return info_; }
  std::string controllerName() const;
  // The controller's parameters as it was built (null for a static scenario).
  const ParamSet* controllerParams() const { return controller_params_.get(); }
  // The exercise's own law (true), or another controller picked with --controller.
  bool exerciseController() const { return run_->exercise_controller_; }
  // The plug-in that runs (--controller FILE), or null.
  const controllers::ControllerPluginRecord* plugin() const { return plugin_; }
  // The heap allocations counted in the plug-in's compute() (-1: not counted) and its calls.
  long pluginComputeAllocations() const;
  long pluginComputeCalls() const;
  double wallSeconds() const { return wall_s_; }
  // The scenario's plan (after prepare()): its declared reads, traced frames, derived columns.
  const Plan& plan() const { return plan_; }
  long steps() const { return steps_; }

 private:
  void buildLog();
  void buildControllers();
  void checkLogSize() const;
  double loggedRows(int every_step) const;
  const core::Controller* controller() const;  // the (first trial's) controller; null for a static scenario
  void checkStart(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const std::string& what,
                  const std::string& model) const;
  void noteJointLimits(Report& report) const;
  // The checks of the exercise's own law (Plan::own_law_checks): made when that law runs, else each
  // not applicable with the reason and a note of how many.
  void evaluateByScope(Report& report) const;
  // The signals the own law's checks read (Plan::own_law_reads), in the log's schema before the run.
  void requireOwnLawSignals(const sim::Recorder& schema) const;
  void appendDerived();

  std::shared_ptr<const Scenario> scenario_;
  ScenarioInfo info_;
  std::shared_ptr<const ParamSet> params_;
  double duration_s_, dt_s_;
  int refine_level_;
  std::unique_ptr<Run> run_;
  ControllerSelection selection_;
  Plan plan_;
  // The controller, or one per trial (Plan::trial_controllers); empty for a static scenario.
  std::vector<std::unique_ptr<core::Controller>> controllers_;
  std::unique_ptr<ParamSet> controller_params_;
  const controllers::ControllerPluginRecord* plugin_ = nullptr;
  std::vector<std::unique_ptr<sim::Simulation>> sims_;  // one, or one per trial (Plan::trial_controllers)
  int trial_ = 0;  // the trial being run (the log's trial column)
  Eigen::VectorXd q0_, qd0_;
  std::vector<int> traced_site_, traced_body_;
  std::vector<double> row_;
  std::function<bool()> stop_;
  std::function<std::string()> stop_reason_;
  bool interrupted_ = false;
  CostOptions cost_;
  double wall_s_ = 0;
  long steps_ = 0;
};

// summary.json as far as the run decides it: scenario, model, controller, params, dt, duration,
// trials, steps, wall_s, final, values, checks, counts (the app adds status and outputs).
nlohmann::json summaryJson(const Runner& runner, const Report& report);

}  // namespace robosim::scenarios
