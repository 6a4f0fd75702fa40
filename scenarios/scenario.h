// A scenario states one exercise and nothing else: its parameters, how they bind to model
// quantities, and its plan: the task and controller (and reference), its trials, and an assessment
// that computes its values, checks and pictures through the query API of the completed run (run.h). The runner (runner.h) adds
// the common parameters, loads and binds the models, simulates, logs and writes every output.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "core/controller.h"
#include "core/task.h"
#include "scenarios/binding.h"
#include "scenarios/check.h"
#include "scenarios/column.h"
#include "scenarios/params.h"
#include "scenarios/run.h"
#include "scenarios/visuals.h"

namespace robosim::scenarios {

struct ScenarioInfo {
  std::string name;         // the binary's name
  std::string seed;         // the seed exercise, e.g. "000 ex. 2"
  std::string robot;        // e.g. "RP planar, horizontal plane"
  std::string model;        // default plant file
  std::string controller_model = "plant";  // default controller model ('plant': the plant's own)
  std::string description;  // a paragraph for --help
  double duration_s = 1;    // default --duration: the length of one trial [s]
  double dt_s = 1e-3;       // default --dt [s]
  std::vector<double> q0, qd0;  // default initial state of every trial
  bool velocity_commands = false;  // adds the common parameter 'velocity' (ideal | servo)
  double video_time_scale = 1;     // seconds of rollout.mp4 per simulated second (4: quarter speed)
  // Every check reads the plant's logged state and the task, never a controller's own signals, so
  // any registered controller (--controller) can run on the exercise and be graded; false: only
  // the exercise's own law runs on it (its checks still read that law's signals).
  bool grades_any_controller = false;
};

// A registered controller (controllers/registry.h) and the values the exercise prescribes for its
// parameters: how a scenario names its own law.
struct ControllerChoice {
  std::string name;  // empty: none (a static scenario)
  std::vector<std::pair<std::string, std::vector<double>>> numbers;
  std::vector<std::pair<std::string, std::string>> texts;

  ControllerChoice& set(const std::string& key, double v) { return set(key, std::vector<double>{v}); }
  ControllerChoice& set(const std::string& key, const Eigen::VectorXd& v) {
    return set(key, std::vector<double>(v.data(), v.data() + v.size()));
  }
  ControllerChoice& set(const std::string& key, std::vector<double> v) {
    numbers.emplace_back(key, std::move(v));
    return *this;
  }
  ControllerChoice& set(const std::string& key, std::string v) {
    texts.emplace_back(key, std::move(v));
    return *this;
  }
  ControllerChoice& set(const std::string& key, const char* v) { return set(key, std::string(v)); }
};

// A joint the scenario's models must have, in this order of dofs.
struct JointRequirement {
  std::string name;
  int type;  // mjJNT_HINGE or mjJNT_SLIDE
  // The joint's axis in its body's frame, sign included (a slide moving the other way flips the
  // exercise's coordinate); zero: any axis.
  Eigen::Vector3d local_axis = Eigen::Vector3d::Zero();
};

// Where gravity must point for a planar exercise: along the plane's normal (or off: the motion
// does not feel it) or within the plane (a vertical plane: g(q) in the equations).
enum class PlaneGravity { kNormalOrOff, kInPlane };

// What plan() sees: the validated parameters and the loaded, bound models.
struct Setup {
  const ParamSet& params;
  const mjModel* plant;
  const mjModel* controller_model;  // the plant itself unless 'controller_model' names a file
  double duration_s, dt_s;
  // Throws core::ModelError saying what differs when a model lacks the joints.
  void requireJoints(const std::vector<JointRequirement>& joints) const;
  // A planar exercise: every hinge of the plant and the controller model turns about `normal`
  // (world frame, at qpos0; the sign too, since the angles' sense depends on it) and every slide
  // moves within the plane. Throws core::ModelError naming the joint and its axis otherwise.
  // Gravity must be as `gravity` says.
  void requirePlane(const Eigen::Vector3d& normal, const std::string& plane_name, PlaneGravity gravity) const;
};

// A column computed from the completed log (a closed form at every logged time, a Lyapunov
// function) and added to it, so that plots and log.csv show it beside the simulation.
struct DerivedColumn {
  std::string name, unit;
  std::function<std::vector<double>(const Run& run)> values;  // one per logged row
  // Computed from the exercise's own law's signals (a Lyapunov function of its estimates): left out
  // of the log when another controller (--controller) runs.
  bool own_law_only = false;
};

// One pass over the log that feeds several derived columns (a replay of every row on the plant):
// the returned function computes it on a run's first call and keeps it while the run and its row
// count stay the same; each column picks its part. The kept result belongs to the columns that share
// the function (one plan's), never to a scenario or an assessment.
template <class T>
std::function<const T&(const Run&)> sharedPass(std::function<T(const Run&)> compute) {
  struct Kept {
    std::function<T(const Run&)> compute;
    const Run* run = nullptr;
    size_t rows = 0;
    T value{};
  };
  auto kept = std::make_shared<Kept>();
  kept->compute = std::move(compute);
  return [kept](const Run& run) -> const T& {
    if (kept->run != &run || kept->rows != run.log().rows()) {
      kept->value = kept->compute(run);
      kept->run = &run;
      kept->rows = run.log().rows();
    }
    return kept->value;
  };
}

// A derived column that is a function of (t, trial) alone.
DerivedColumn closedFormColumn(std::string name, std::string unit, std::function<double(double t_s, int trial)> f);
// MuJoCo's kinetic energy (mj_energyVel) of `model` at every logged state [J].
DerivedColumn kineticEnergyColumn(std::string name, const mjModel* model);

// The initial state of one trial.
struct TrialStart {
  Eigen::VectorXd q0, qd0;  // (nq), (nv)
};

// What one plan() fixed for a rollout and what its checks and pictures are computed from: the
// exercise's parameters as read, its references, closed forms and trials. Immutable once plan()
// returns; the plan's derived columns share it (a std::shared_ptr, never a scenario's `this`), so a
// rerun (dt/2, dt/4) is another plan() of the same const scenario with an assessment of its own.
class Assessment {
 public:
  virtual ~Assessment() = default;
  // The named values and checks of the completed run (of a failed one too if the next says so:
  // run.completed() tells which).
  virtual void evaluate(const Run& run, Report& report) const = 0;
  // Each check declares its scope by where it is made. evaluate(): the task, whatever law runs.
  // evaluateOwnLaw(): the exercise's own law with its prescribed gains (a PID's poles, an adaptive
  // law's Lyapunov function), made only when that law runs (the exercise's, or a plug-in or Python
  // controller that implements it); the names it may make are Plan::own_law_checks, which the runner
  // lists as not applicable, with the reason, when another law runs. evaluateAnotherLaw(): what
  // another law is graded on in their place (the task's outcome without the law's closed form).
  virtual void evaluateOwnLaw(const Run& run, Report& report) const {
    (void)run;
    (void)report;
  }
  virtual void evaluateAnotherLaw(const Run& run, Report& report) const {
    (void)run;
    (void)report;
  }
  virtual bool evaluatesFailedRuns() const { return false; }
  virtual Visuals visuals(const Run& run) const = 0;
};

struct Plan {
  // Owns what evaluate() and visuals() read; set by plan() (planWith() below does it).
  std::shared_ptr<const Assessment> assessment;

  // What the exercise asks of a controller: references, frames, command kind, joint range, ...
  core::Task task;
  // The exercise's own law (empty name: a static scenario, no rollout). The runner builds it, or
  // the controller --controller names, from `task` through the registry.
  ControllerChoice controller;
  int trials = 1;
  // Trials that differ in the exercise's law (variants of one law side by side): one choice per
  // trial, each built on its own; `controller` stays empty. They must name the same controller, so
  // that the trials fill the same log columns. Another controller (--controller) runs every trial.
  std::vector<ControllerChoice> trial_controllers;
  // A static scenario (no controller) read over time: one row at every dt of the duration with the
  // plant at rest at q0, for sensors sampled while loads change (derived columns compute them);
  // false: one row at t = 0.
  bool sample_at_rest = false;
  std::vector<TrialStart> starts;  // one per trial; empty: every trial from the q0, qd0 parameters
  std::vector<std::string> actuated_joints;  // empty: the motors' dofs, or every dof
  std::vector<std::string> traced;           // plant sites/bodies logged as <name>_x, _y, _z
  std::vector<DerivedColumn> derived;
  // Log columns that evaluate() and visuals() read: resolved against the log's schema (and the
  // derived columns) once the controllers are configured and before anything runs, so a misspelt
  // name is a programming error (exit 2) naming it and the columns there are, not a failed run.
  std::vector<std::string> reads;
  // A read declared with a typed handle: the name joins `reads`, and the handle is resolved to the
  // column's position with them, before the first step (scenarios/column.h).
  Column read(const std::string& column) {
    reads.push_back(column);
    read_handles.push_back(std::make_shared<Column::State>(Column::State{column, -1}));
    return Column(read_handles.back());
  }
  std::vector<std::shared_ptr<Column::State>> read_handles;
  // Columns read only when the exercise's own law runs (its signals, e.g. a PID's integral action),
  // each with what it is: resolved like `reads` then, and not read for another controller
  // (--controller). A plug-in or Python controller that implements the law must publish them; one
  // that does not is refused before the run, naming the signal and its meaning.
  struct LawSignal {
    std::string column;
    std::string meaning;  // with its unit: "the PID's integral action KI z [N]"
  };
  std::vector<LawSignal> own_law_reads;
  // The checks Assessment::evaluateOwnLaw() may make (their scope: the exercise's own law). For
  // another law each is not applicable, and the run says how many and how to be graded as that law.
  std::vector<std::string> own_law_checks;
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual ScenarioInfo info() const = 0;
  // The exercise's own parameters (the runner adds model, controller_model, q0, qd0,
  // integrator, timing, control_period).
  virtual std::vector<ParamSpec> params() const = 0;
  // Which parameters set which model quantities (they may depend on a variant parameter).
  virtual std::vector<Binding> bindings(const ParamSet& params) const {
    (void)params;
    return {};
  }
  // The plant file when the parameter 'model' is not set (a variant may pick another model).
  virtual std::string defaultModel(const ParamSet& params) const {
    (void)params;
    return info().model;
  }
  // Builds the task, the controller choice, the trials and the assessment from the parameters;
  // called once per rollout (again for the runs at dt/2, dt/4 that measure discretization
  // errors), and const: a scenario keeps no state between its phases or its runs. Throws
  // ParamError, core::ConfigError, core::ModelError or core::TrajectoryError for bad input (exit 2).
  virtual Plan plan(const Setup& setup) const = 0;
};

// The usual way to write plan(): `return planWith<MyAssessment>(setup);`, where MyAssessment
// derives from Assessment and has `Plan make(const std::shared_ptr<const MyAssessment>& self,
// const Setup& setup)`, which reads the parameters into its members and returns the plan; its
// derived columns capture `self`. The plan then owns the assessment.
template <class A>
Plan planWith(const Setup& setup) {
  auto assessment = std::make_shared<A>();
  Plan plan = assessment->make(assessment, setup);
  plan.assessment = std::move(assessment);
  return plan;
}

}  // namespace robosim::scenarios
