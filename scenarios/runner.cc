#include "scenarios/runner.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "controllers/guarded_controller.h"
#include "controllers/registry.h"
#include "core/errors.h"
#include "core/model_terms.h"
#include "scenarios/catalog.h"
#include "scenarios/refiner.h"
#include "sim/model_loader.h"

namespace robosim::scenarios {

namespace {

constexpr double kMaxSteps = 1e7;  // per run, all trials
// log.csv: at most about 22 bytes a cell (up to 17 significant digits, exponent and a comma); the log is also held in memory
// (8 bytes a cell) until written.
constexpr double kMaxLogBytes = 2e9;
constexpr double kCsvBytesPerCell = 22;

sim::Integrator integratorFrom(const std::string& s) { return s == "euler" ? sim::Integrator::kEuler : sim::Integrator::kRK4; }
sim::ControlTiming timingFrom(const std::string& s) {
  return s == "sampled" ? sim::ControlTiming::kSampled : sim::ControlTiming::kContinuous;
}

std::string jointColumn(const mjModel* m, int j) {
  const char* n = mj_id2name(m, mjOBJ_JOINT, j);
  return n && *n ? n : "joint" + std::to_string(j);
}

// The exercise's parameter that gives its own law's parameter `key` its value (`value`): the one named
// the same but for case (KP for kp), else the only number whose value is the same; "" when none is.
std::string exerciseKeyFor(const ParamSet& exercise, const std::string& key, const std::vector<double>& value) {
  const auto lower = [](std::string t) {
    for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return t;
  };
  std::vector<std::string> same_value, components;
  for (const ParamSpec& s : exercise.specs()) {
    if (s.kind != ParamSpec::Kind::kNumber && s.kind != ParamSpec::Kind::kVector) continue;
    if (lower(s.key) == lower(key)) return s.key + "=VALUE";
    const std::vector<double>& v = exercise.numbers(s.key);
    if (v == value) same_value.push_back(s.key);
    // A per-axis gain made of several of the exercise's numbers: kp = (kp_t, kp_n).
    if (v.size() == 1 && lower(s.key).rfind(lower(key), 0) == 0 && std::find(value.begin(), value.end(), v[0]) != value.end()) {
      components.push_back(s.key);
    }
  }
  if (same_value.size() == 1) return same_value.front() + "=VALUE";
  std::string joined;
  for (const std::string& k : components) joined += (joined.empty() ? "" : " --set ") + k + "=VALUE";
  return components.size() > 1 ? joined : std::string();
}

}  // namespace

DerivedColumn closedFormColumn(std::string name, std::string unit, std::function<double(double, int)> f) {
  return {std::move(name), std::move(unit), [f = std::move(f)](const Run& run) {
            const auto t = run.series("t"), trial = run.series("trial");
            std::vector<double> v(t.size());
            for (size_t k = 0; k < t.size(); ++k) v[k] = f(t[k], static_cast<int>(trial[k]) - 1);
            return v;
          }};
}

DerivedColumn kineticEnergyColumn(std::string name, const mjModel* model) {
  return {std::move(name), "J", [model](const Run& run) {
            std::vector<double> T;
            T.reserve(run.log().rows());
            replayStates(run, model, [&](const Row&, mjModel* m, mjData* d) {
              mj_energyVel(m, d);
              T.push_back(d->energy[1]);
            });
            return T;
          }};
}

void Setup::requireJoints(const std::vector<JointRequirement>& joints) const {
  auto check = [&](const mjModel* m, const std::string& which) {
    for (size_t k = 0; k < joints.size(); ++k) {
      const JointRequirement& r = joints[k];
      const char* type = r.type == mjJNT_HINGE ? "hinge" : "slide";
      const int j = mj_name2id(m, mjOBJ_JOINT, r.name.c_str());
      std::string have;
      for (int i = 0; i < m->njnt; ++i) have += (i ? ", " : "") + jointColumn(m, i);
      if (j < 0) {
        throw core::ModelError("the " + which + " has no joint '" + r.name + "' (" + type + "); its joints: " + have);
      }
      if (m->jnt_type[j] != r.type) throw core::ModelError("the " + which + "'s joint '" + r.name + "' is not a " + type);
      const Eigen::Vector3d axis(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]);
      if (r.local_axis.squaredNorm() > 0 && !(axis.normalized().dot(r.local_axis.normalized()) > 1 - 1e-9)) {
        char msg[320];
        std::snprintf(msg, sizeof(msg),
                      "the %s's joint '%s' has the axis (%.4g, %.4g, %.4g) in its body; the scenario needs "
                      "(%.4g, %.4g, %.4g): the exercise's coordinate runs that way",
                      which.c_str(), r.name.c_str(), axis[0], axis[1], axis[2], r.local_axis[0], r.local_axis[1],
                      r.local_axis[2]);
        throw core::ModelError(msg);
      }
      if (m->jnt_dofadr[j] != static_cast<int>(k)) {
        throw core::ModelError("the " + which + "'s joint '" + r.name + "' is dof " + std::to_string(m->jnt_dofadr[j]) +
                               ", the scenario needs it as dof " + std::to_string(k));
      }
    }
  };
  check(plant, "plant");
  if (controller_model != plant) check(controller_model, "controller model");
}

void Setup::requirePlane(const Eigen::Vector3d& normal, const std::string& plane_name, PlaneGravity gravity) const {
  const Eigen::Vector3d n = normal.normalized();
  auto check = [&](const mjModel* m, const std::string& which) {
    const Eigen::Vector3d g(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
    const double g_normal = std::abs(g.dot(n)), g_in_plane = (g - g.dot(n) * n).norm();
    const bool g_ok = gravity == PlaneGravity::kInPlane ? g_normal <= 1e-9 * std::max(1.0, g.norm())
                                                         : g_in_plane <= 1e-9 * std::max(1.0, g.norm());
    if (!g_ok) {
      char msg[400];
      std::snprintf(msg, sizeof(msg),
                    "the %s's gravity (%.4g, %.4g, %.4g) m/s^2 has %.4g m/s^2 %s; the scenario's robot moves in %s, "
                    "where gravity %s",
                    which.c_str(), g[0], g[1], g[2], gravity == PlaneGravity::kInPlane ? g_normal : g_in_plane,
                    gravity == PlaneGravity::kInPlane ? "across the plane" : "within the plane", plane_name.c_str(),
                    gravity == PlaneGravity::kInPlane ? "lies in the plane" : "is normal to the plane (or off)");
      throw core::ModelError(msg);
    }
    mjData* d = mj_makeData(m);
    const core::DataPtr guard(d);
    mj_kinematics(m, d);  // at qpos0: the joint axes in the world (xaxis)
    for (int j = 0; j < m->njnt; ++j) {
      const int type = m->jnt_type[j];
      if (type != mjJNT_HINGE && type != mjJNT_SLIDE) continue;
      Eigen::Vector3d a(d->xaxis[3 * j], d->xaxis[3 * j + 1], d->xaxis[3 * j + 2]);
      const bool ok = type == mjJNT_HINGE ? a.dot(n) > 1 - 1e-9 : std::abs(a.dot(n)) < 1e-9;
      if (ok) continue;
      a = a.unaryExpr([](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; });  // no -2.2e-16 in the message
      char msg[400];
      std::snprintf(msg, sizeof(msg),
                    "the %s's joint '%s' (%s) has the world axis (%.4g, %.4g, %.4g); the scenario's robot moves in %s, "
                    "so a hinge must turn about (%.4g, %.4g, %.4g) and a slide move within that plane",
                    which.c_str(), jointColumn(m, j).c_str(), type == mjJNT_HINGE ? "hinge" : "slide", a[0], a[1], a[2],
                    plane_name.c_str(), n[0], n[1], n[2]);
      throw core::ModelError(msg);
    }
  };
  check(plant, "plant");
  if (controller_model != plant) check(controller_model, "controller model");
}

ParamSet makeParamSet(const Scenario& sc) {
  const ScenarioInfo info = sc.info();
  std::vector<ParamSpec> specs = {
      ParamSpec::text("model", info.model, "plant model file (MJCF .xml or URDF .urdf)"),
      ParamSpec::text("controller_model", info.controller_model,
                      "model the controller takes M, c, g, J from; 'plant' = the plant's own"),
      ParamSpec::vector("q0", info.q0, "", "initial joint position of every trial (model units: rad, m)"),
      ParamSpec::vector("qd0", info.qd0, "", "initial joint velocity of every trial (rad/s, m/s)"),
  };
  for (ParamSpec& s : sc.params()) specs.push_back(std::move(s));
  specs.push_back(ParamSpec::choice("integrator", "rk4", {"rk4", "euler"},
                                    "integrator of plant and controller state (euler: MuJoCo's semi-implicit)"));
  specs.push_back(ParamSpec::choice("timing", "continuous", {"continuous", "sampled"},
                                    "control timing: every integrator stage, or zero-order hold"));
  specs.push_back(ParamSpec::number("control_period", 0, "s", "zero-order-hold period when timing=sampled; 0 = dt")
                      .nonNegative());
  if (info.velocity_commands) {
    specs.push_back(ParamSpec::choice("velocity", "ideal", {"ideal", "servo"},
                                      "joint-velocity commands: followed exactly, or by a computed-torque servo"));
  }
  return ParamSet(std::move(specs));
}

Runner::Runner(std::shared_ptr<const Scenario> scenario, const ParamSet& params, double duration_s, double dt_s,
               int refine_level, ControllerSelection controller)
    : scenario_(std::move(scenario)),
      info_(scenario_->info()),
      params_(std::make_shared<const ParamSet>(params)),
      duration_s_(duration_s),
      dt_s_(dt_s),
      refine_level_(refine_level),
      run_(std::make_unique<Run>()),
      selection_(std::move(controller)) {}

Runner::~Runner() = default;

const core::Controller* Runner::controller() const { return controllers_.empty() ? nullptr : controllers_.front().get(); }

std::string Runner::controllerName() const { return controller() ? controller()->name() : "none"; }

// The exercise's law, or the one --controller names, built from the plan's task through the
// registry: its parameters' defaults, the exercise's values (its own law only), the --config
// file's controller section, then --controller-set. Bad input throws ParamError or ConfigError.
void Runner::buildControllers() {
  const bool per_trial = !plan_.trial_controllers.empty();
  if (per_trial && !plan_.controller.name.empty()) throw std::logic_error("a plan has either one controller or one per trial");
  if (per_trial && static_cast<int>(plan_.trial_controllers.size()) != plan_.trials) {
    throw std::logic_error("a scenario's plan needs one controller per trial");
  }
  const std::string own = per_trial ? plan_.trial_controllers.front().name : plan_.controller.name;
  for (const auto& c : plan_.trial_controllers) {
    if (c.name != own) throw std::logic_error("the trials' controllers must be one registered controller");
  }
  const bool chosen = !selection_.name.empty() || !selection_.sets.empty() || !selection_.config.empty() ||
                      !selection_.controller_config_path.empty() || selection_.factory;
  if (own.empty()) {
    if (chosen) {
      throw ParamError(info_.name + " has no controller (the plant is read at rest): --controller, --controller-set, "
                       "--controller-config and a config file's controller section do not apply");
    }
    return;
  }
  const controllers::ControllerFactory* embedded = selection_.factory.get();
  const std::string name = embedded ? embedded->name : selection_.name.empty() ? own : selection_.name;
  const controllers::ControllerFactory& factory = embedded ? *embedded : controllers::findController(name);  // ConfigError: unknown
  if (!embedded && controllers::isPluginPath(name)) plugin_ = &controllers::loadControllerPlugin(name);
  // The exercise's own law, or a plug-in (or an embedding program's controller) that re-implements
  // it (core/plugin.h, "implements"): graded as the exercise's law, with the exercise's values of its
  // parameters.
  const bool exercise = embedded ? selection_.implements == own : name == own || (plugin_ && plugin_->implements == own);
  if (!exercise && !info_.grades_any_controller) {
    std::string open;
    for (const auto& e : scenarioCatalog()) {
      if (e.make()->info().grades_any_controller) open += (open.empty() ? "" : ", ") + e.name;
    }
    throw ParamError(info_.name + "'s checks still read its own law's signals (" + own +
                     "), so it cannot grade another controller yet; --controller works on: " + open);
  }
  run_->exercise_controller_ = exercise;
  run_->controller_name_ = plugin_ ? plugin_->name : name;
  // One parameter set per trial: the exercise's values differ between its variants.
  const std::vector<ControllerChoice> choices =
      per_trial ? plan_.trial_controllers : std::vector<ControllerChoice>{plan_.controller};
  for (const ControllerChoice& choice : choices) {
    auto p = std::make_unique<ParamSet>(controllers::controllerParams(factory));
    if (exercise) {
      try {
        for (const auto& [key, values] : choice.numbers) p->setNumbers(key, values, "the exercise");
        for (const auto& [key, value] : choice.texts) p->setText(key, value, "the exercise");
      } catch (const ParamError& e) {
        if (!plugin_ && !embedded) throw;
        throw ParamError("controller plug-in '" + name + "' implements " + own + ", whose parameters the exercise sets: " +
                         e.what() + " (declare the parameters of robosim's " + own + ", see --list-params)");
      }
    }
    // The user's settings: the config file's controller section, then --controller-set. Keys the
    // exercise gave its own law are refused: its checks' closed forms are computed from them.
    ParamSet user = controllers::controllerParams(factory);
    const std::string section = selection_.config_path + ", controller section";
    const std::string own_file = selection_.controller_config_path;
    for (const auto& [key, value] : selection_.config) user.set(key, value, section);
    for (const auto& [key, value] : selection_.controller_config) user.set(key, value, own_file);
    for (const std::string& s : selection_.sets) user.setAssignment(s, "--controller-set");
    for (const std::string& key : user.setKeys()) {
      if (exercise && p->wasSet(key)) {
        std::vector<double> value;
        for (const auto& [k, v] : choice.numbers) {
          if (k == key) value = v;
        }
        const std::string own_key = exerciseKeyFor(*params_, key, value);
        throw ParamError("controller parameter '" + key + "' of " + name +
                         " is the exercise's (its checks' closed forms use it): change it with " +
                         (own_key.empty() ? std::string("--set (see --list-params)") : "--set " + own_key));
      }
    }
    for (const auto& [key, value] : selection_.config) p->set(key, value, section);
    for (const auto& [key, value] : selection_.controller_config) p->set(key, value, own_file);
    for (const std::string& s : selection_.sets) p->setAssignment(s, "--controller-set");
    std::unique_ptr<core::Controller> c = factory.make(plan_.task, *p);
    if (c->commandKind() != plan_.task.command) {
      const auto kind = [](core::CommandKind k) -> std::string {
        if (k == core::CommandKind::kTorque) return "joint torques";
        if (k == core::CommandKind::kJointVelocity) return "joint velocities";
        return "a command kind robosim does not know (CommandKind(" + std::to_string(static_cast<int>(k)) + "))";
      };
      throw core::ConfigError("controller '" + name + "' commands " + kind(c->commandKind()) + ", but " + info_.name +
                              "'s plant takes " + kind(plan_.task.command));
    }
    controllers_.push_back(std::move(c));
    if (!controller_params_) controller_params_ = std::move(p);
    if (!exercise) break;  // another controller: one instance, every trial
  }
}

void Runner::prepare() {
  const ParamSet& p = *params_;
  const double scale = std::ldexp(1.0, -refine_level_);
  RunSettings& s = run_->settings_;
  s.duration_s = duration_s_;
  s.dt_s = dt_s_ * scale;
  s.integrator = integratorFrom(p.text("integrator"));
  s.timing = timingFrom(p.text("timing"));
  const double period = p.number("control_period");
  s.control_period_s = (period > 0 ? period : dt_s_) * scale;
  if (info_.velocity_commands) {
    s.velocity = p.text("velocity") == "servo" ? sim::VelocityRealization::kServo : sim::VelocityRealization::kIdeal;
  }
  run_->params_ = params_;

  const std::string model = p.wasSet("model") ? p.text("model") : scenario_->defaultModel(p);
  run_->model_path_ = model;
  run_->plant_ = sim::loadModel(model);
  run_->model_file_ = std::filesystem::absolute(sim::resolveModelPath(model)).lexically_normal().string();
  if (p.text("controller_model") != "plant") run_->controller_model_ = sim::loadModel(p.text("controller_model"));
  const mjModel* plant = run_->plant();
  q0_ = p.vector("q0");
  qd0_ = p.vector("qd0");
  if (q0_.size() != plant->nq || qd0_.size() != plant->nv) {
    throw core::ModelError("model '" + model + "' has nq = " + std::to_string(plant->nq) + ", nv = " +
                           std::to_string(plant->nv) + ", but this scenario's q0, qd0 have " +
                           std::to_string(q0_.size()) + " and " + std::to_string(qd0_.size()) + " entries");
  }
  const std::vector<Binding> bindings = scenario_->bindings(p);
  applyBindings(run_->plant_.get(), bindings, p, true);
  if (run_->controller_model_) applyBindings(run_->controller_model_.get(), bindings, p, false);
  const Setup setup{p, plant, run_->controllerModel(), duration_s_, s.dt_s};
  plan_ = scenario_->plan(setup);
  if (!plan_.assessment) throw std::logic_error(info_.name + "'s plan() returned no assessment (see planWith())");
  run_->trials_ = plan_.trials;
  run_->refiner_ = std::make_shared<Refiner>(scenario_, params_, duration_s_, dt_s_, refine_level_, selection_, plan_.trials,
                                             kMaxSteps);
  run_->refiner_->setStopRequest(stop_, stop_reason_);
  if (plan_.trials < 1) throw std::invalid_argument("a scenario needs at least one trial");
  if (!plan_.starts.empty() && static_cast<int>(plan_.starts.size()) != plan_.trials) {
    throw std::logic_error("a scenario's plan needs one start per trial");
  }
  if (plan_.starts.empty()) {
    checkStart(q0_, qd0_, "q0", model);
  } else {
    for (size_t k = 0; k < plan_.starts.size(); ++k) {
      checkStart(plan_.starts[k].q0, plan_.starts[k].qd0, "the start of trial " + std::to_string(k + 1), model);
    }
  }
  // The cost limit: the log keeps every step in memory (tens of bytes a column).
  const double total_steps = plan_.trials * std::round(duration_s_ / s.dt_s);
  if (refine_level_ == 0 && total_steps > kMaxSteps && !cost_.force) {
    char msg[320];
    std::snprintf(msg, sizeof(msg),
                  "the run would take %.4g steps (trials x duration / dt), above the limit of %.0e: raise --dt or "
                  "lower --duration, or pass --force (every step is held in memory, and again in the reruns at dt/2 "
                  "and dt/4 that size the tolerances)",
                  total_steps, kMaxSteps);
    throw ParamError(msg);
  }
  if (s.timing == sim::ControlTiming::kSampled && s.control_period_s > duration_s_ * std::ldexp(1.0, -refine_level_)) {
    char msg[160];
    std::snprintf(msg, sizeof(msg), "control_period (%g s) exceeds --duration (%g s)", period, duration_s_);
    throw ParamError(msg);
  }
  // A period without sampling would be ignored silently: refused (0, "dt", changes nothing).
  if (s.timing == sim::ControlTiming::kContinuous && p.wasSet("control_period") && period != 0) {
    throw ParamError("control_period applies only with timing=sampled (the zero-order hold's period); with timing=" +
                     std::string("continuous the controller is evaluated at every integrator stage: add --set ") +
                     "timing=sampled, or leave control_period out");
  }
  if (s.timing == sim::ControlTiming::kSampled) {  // checked here for static scenarios too (no simulation)
    const double steps = s.control_period_s / s.dt_s;
    if (std::abs(std::round(steps) - steps) > 1e-9 * std::max(1.0, steps)) {
      char msg[200];
      std::snprintf(msg, sizeof(msg), "control_period (%g s) must be a whole multiple of dt (%g s)", period, s.dt_s);
      throw ParamError(msg);
    }
  }
  buildControllers();
  // A static scenario has no controller and integrates nothing: settings of the closed loop would be
  // silently ignored, so they are refused (after the checks every scenario makes of them).
  if (!controller()) {
    for (const char* key : {"controller_model", "integrator", "timing", "control_period", "velocity"}) {
      if (p.wasSet(key)) {
        throw ParamError("parameter '" + std::string(key) + "' does not apply to " + info_.name +
                         ": it has no controller and integrates nothing (the plant is read at rest)");
      }
    }
  }
  if (!controller()) {  // a static scenario: one logged row, the plant at q0
    run_->trials_ = 1;
    buildLog();
    return;
  }

  sim::SimulationOptions o;
  o.dt_s = s.dt_s;
  o.integrator = s.integrator;
  o.timing = s.timing;
  o.control_period_s = s.control_period_s;
  o.velocity = s.velocity;
  o.actuated_joints = plan_.actuated_joints;
  for (auto& c : controllers_) {
    sims_.push_back(std::make_unique<sim::Simulation>(run_->plant_.get(), run_->controller_model_.get(), *c, o));
  }
  buildLog();
}

// Sizes, and every limited joint inside its range (of the bound model: a range may be a parameter).
void Runner::checkStart(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const std::string& what,
                        const std::string& model) const {
  const mjModel* plant = run_->plant();
  if (q.size() != plant->nq || qd.size() != plant->nv) {
    throw core::ModelError("model '" + model + "' has nq = " + std::to_string(plant->nq) + ", nv = " +
                           std::to_string(plant->nv) + ", but " + what + " has " + std::to_string(q.size()) +
                           " and " + std::to_string(qd.size()) + " entries");
  }
  for (int j = 0; j < plant->njnt; ++j) {
    const int type = plant->jnt_type[j];
    if (!plant->jnt_limited[j] || (type != mjJNT_HINGE && type != mjJNT_SLIDE)) continue;
    const double v = q[plant->jnt_qposadr[j]], lo = plant->jnt_range[2 * j], hi = plant->jnt_range[2 * j + 1];
    if (!(v >= lo && v <= hi)) {
      char msg[320];
      std::snprintf(msg, sizeof(msg), "%s puts joint '%s' at %g, outside its range [%g, %g] in '%s'", what.c_str(),
                    jointColumn(plant, j).c_str(), v, lo, hi, model.c_str());
      throw ParamError(msg);
    }
  }
}

// Rows of a log that keeps every `every`-th step of each trial and its last row: a double, since
// --force may ask for 1e300 s.
double Runner::loggedRows(int every_step) const {
  const double steps = std::round(duration_s_ / run_->settings_.dt_s);
  const double every = std::max(1, every_step);
  // Per trial: rows 0, N, 2N, ... and the last one.
  const double per_trial = std::floor(steps / every) + 1 + (std::fmod(steps, every) != 0 ? 1 : 0);
  return controller() ? plan_.trials * per_trial : (plan_.sample_at_rest ? per_trial : 1.0);
}

double Runner::estimatedLogBytes() const {
  return loggedRows(cost_.log_every) * (run_->log_.columns().size() + plan_.derived.size()) * kCsvBytesPerCell;
}

// Refuses a run whose log.csv would exceed kMaxLogBytes, before anything is simulated; and, even
// with --force, one whose logs would not fit in this machine's memory.
void Runner::checkLogSize() const {
  if (refine_level_ != 0) return;
  // 8 bytes a cell, every step at dt and in the reruns at dt/2 and dt/4: 7 logs' worth.
  const double memory_bytes = loggedRows(1) * (run_->log_.columns().size() + plan_.derived.size()) * 8 * 7;
  const double physical_bytes = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  if (physical_bytes > 0 && memory_bytes > 0.8 * physical_bytes) {
    char msg[400];
    std::snprintf(msg, sizeof(msg),
                  "the run would hold about %.3g GB of logs in memory (every step at dt, dt/2 and dt/4), more than "
                  "this machine's %.3g GB allow: raise --dt or lower --duration",
                  memory_bytes / 1e9, physical_bytes / 1e9);
    throw ParamError(msg);
  }
  if (cost_.force) return;
  const double bytes = estimatedLogBytes();
  if (bytes > kMaxLogBytes) {
    const double every = std::ceil(bytes * std::max(1, cost_.log_every) / kMaxLogBytes);
    char msg[400];
    std::snprintf(msg, sizeof(msg),
                  "log.csv would be about %.3g GB (%zu columns), above the limit of %.0f GB: write every Nth step with "
                  "--log-every %.0f (or more), raise --dt, lower --duration, or pass --force",
                  bytes / 1e9, run_->log_.columns().size() + plan_.derived.size(), kMaxLogBytes / 1e9, every);
    throw ParamError(msg);
  }
}

std::vector<bool> Runner::csvRows() const {
  const size_t n = run_->log().rows();
  const int every = std::max(1, cost_.log_every);
  std::vector<bool> keep(n, every == 1);
  if (every == 1) return keep;
  for (int trial = 0; trial < run_->trials(); ++trial) {
    const auto [first, end] = run_->rowsOf(trial);
    for (size_t r = first; r < end; ++r) keep[r] = (r - first) % every == 0 || r + 1 == end;
  }
  return keep;
}

void Runner::buildLog() {
  const mjModel* m = run_->plant();
  const core::ModelTerms names(m, {});  // dof names and units
  const std::vector<bool> actuated = sims_.empty() ? std::vector<bool>(m->nv, false) : sims_[0]->actuated();
  std::vector<std::string> cols = {"t", "trial"};
  auto& units = run_->units_;
  units["t"] = "s";
  for (int j = 0; j < m->njnt; ++j) {
    const std::string name = jointColumn(m, j);
    const int nq = (j + 1 < m->njnt ? m->jnt_qposadr[j + 1] : m->nq) - m->jnt_qposadr[j];
    for (int k = 0; k < nq; ++k) {
      const std::string c = nq == 1 ? name : name + "_" + std::to_string(k);
      cols.push_back(c);
      run_->q_columns_.push_back(c);
      units[c] = names.dofUnit(m->jnt_dofadr[j]);
    }
  }
  for (int i = 0; i < m->nv; ++i) {
    const std::string c = names.dofName(i) + "_dot";
    cols.push_back(c);
    run_->qd_columns_.push_back(c);
    units[c] = std::string(names.dofUnit(i)) + "/s";
  }
  const core::Controller* controller = this->controller();
  const bool torque = !controller || controller->commandKind() == core::CommandKind::kTorque;
  for (int i = 0; i < m->nv; ++i) {
    if (!actuated[i]) continue;
    const std::string c = "u_" + names.dofName(i);
    cols.push_back(c);
    const std::string unit = names.dofUnit(i);
    units[c] = torque ? (unit == "m" ? "N" : "N m") : unit + "/s";
  }
  if (controller) {
    // A controller's names become log.csv's header: a name that is not one (a comma, a space, empty)
    // or that another column has would corrupt it, so it is refused (exit 2).
    const auto add = [&](const core::SignalSpec& s, const char* what) {
      const bool word = !s.name.empty() && !std::isdigit(static_cast<unsigned char>(s.name[0])) &&
                        std::all_of(s.name.begin(), s.name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
      if (!word) {
        throw core::ConfigError("controller '" + controller->name() + "': its " + what + " '" + s.name +
                                "' is not a column name (letters, digits and _, not starting with a digit)");
      }
      if (std::find(cols.begin(), cols.end(), s.name) != cols.end()) {
        throw core::ConfigError("controller '" + controller->name() + "': its " + what + " '" + s.name +
                                "' is already a column of the log (give it another name)");
      }
      cols.push_back(s.name);
      units[s.name] = s.unit;
    };
    for (const auto& s : controller->signals()) add(s, "signal");
    for (const auto& s : controller->state()) add(s, "state");
    for (const auto& s : controller->memory()) add(s, "memory");
  }
  for (const std::string& f : plan_.traced) {
    const int site = mj_name2id(m, mjOBJ_SITE, f.c_str());
    const int body = site >= 0 ? -1 : mj_name2id(m, mjOBJ_BODY, f.c_str());
    if (site < 0 && body < 0) throw core::ModelError("plant has no site or body '" + f + "' to trace");
    traced_site_.push_back(site);
    traced_body_.push_back(body);
    for (const char* a : {"_x", "_y", "_z"}) {
      cols.push_back(f + a);
      units[f + a] = "m";
    }
  }
  for (size_t i = 0; i < cols.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {
      if (cols[i] == cols[k]) throw std::logic_error("log column '" + cols[i] + "' defined twice");
    }
  }
  run_->log_ = sim::Recorder(cols);
  // The typed log: what the scenario reads must be there (or be derived) before anything runs.
  {
    std::vector<std::string> schema = cols;
    for (const DerivedColumn& d : plan_.derived) {
      if (!d.own_law_only || run_->exercise_controller_) schema.push_back(d.name);
    }
    const sim::Recorder resolved(schema);
    resolved.requireColumns(plan_.reads, info_.name + "'s checks or pictures");
    // The typed handles (Plan::read): each column's position, before the first step.
    for (const auto& handle : plan_.read_handles) {
      handle->index = static_cast<long>(std::find(schema.begin(), schema.end(), handle->name) - schema.begin());
    }
    if (run_->exercise_controller_) requireOwnLawSignals(resolved);
  }
  run_->trial_col_ = 1;
  run_->t_col_ = 0;
  row_.assign(cols.size(), 0.0);
  checkLogSize();

  for (auto& sim : sims_) sim->setHook([this, &actuated = sim->actuated()](const sim::Sample& s) {
    size_t c = 0;
    const mjModel* m = s.plant;
    row_[c++] = s.t;
    row_[c++] = trial_ + 1;
    for (int i = 0; i < m->nq; ++i) row_[c++] = s.data->qpos[i];
    for (int i = 0; i < m->nv; ++i) row_[c++] = s.data->qvel[i];
    for (int i = 0; i < m->nv; ++i) {
      if (actuated[i]) row_[c++] = s.command.value[i];
    }
    for (Eigen::Index i = 0; i < s.signals.size(); ++i) row_[c++] = s.signals[i];
    for (Eigen::Index i = 0; i < s.state.size(); ++i) row_[c++] = s.state[i];
    for (Eigen::Index i = 0; i < s.memory.size(); ++i) row_[c++] = s.memory[i];
    for (size_t f = 0; f < traced_site_.size(); ++f) {
      const mjtNum* p = traced_site_[f] >= 0 ? s.data->site_xpos + 3 * traced_site_[f] : s.data->xpos + 3 * traced_body_[f];
      for (int k = 0; k < 3; ++k) row_[c++] = p[k];
    }
    run_->log_.addRow(row_);
  });
}

void Runner::simulate() {
  if (sims_.empty()) {
    // A static scenario: the plant at (q0, qd0), one row (or one per dt), for the queries and the picture.
    const auto t_static = std::chrono::steady_clock::now();
    mjData* d = mj_makeData(run_->plant_.get());
    const core::DataPtr guard(d);
    for (int i = 0; i < run_->plant()->nq; ++i) d->qpos[i] = q0_[i];
    for (int i = 0; i < run_->plant()->nv; ++i) d->qvel[i] = qd0_[i];
    mj_forward(run_->plant(), d);
    std::vector<double> row = {0.0, 1.0};
    for (int i = 0; i < run_->plant()->nq; ++i) row.push_back(q0_[i]);
    for (int i = 0; i < run_->plant()->nv; ++i) row.push_back(qd0_[i]);
    for (size_t f = 0; f < traced_site_.size(); ++f) {
      const mjtNum* p = traced_site_[f] >= 0 ? d->site_xpos + 3 * traced_site_[f] : d->xpos + 3 * traced_body_[f];
      row.insert(row.end(), p, p + 3);
    }
    const long n = plan_.sample_at_rest ? std::lround(duration_s_ / run_->settings_.dt_s) : 0;
    run_->log_.reserve(n + 1);
    for (long k = 0; k <= n; ++k) {
      row[0] = k * run_->settings_.dt_s;
      run_->log_.addRow(row);
    }
    steps_ = n;
    appendDerived();  // the readings' columns: the sensing this scenario is about
    wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_static).count();
    return;
  }
  const long n = std::lround(duration_s_ / run_->settings_.dt_s);
  run_->log_.reserve(static_cast<size_t>(plan_.trials) * (n + 1));
  const auto t0 = std::chrono::steady_clock::now();
  try {
    for (trial_ = 0; trial_ < plan_.trials; ++trial_) {
      sim::Simulation& sim = *sims_[sims_.size() == 1 ? 0 : trial_];
      if (plan_.starts.empty()) sim.startTrial(q0_, qd0_);
      else sim.startTrial(plan_.starts[trial_].q0, plan_.starts[trial_].qd0);
      for (long k = 0; k < n; ++k) {
        if (stop_ && stop_()) break;
        sim.step();
        ++steps_;
      }
      if (stop_ && stop_()) {
        interrupted_ = true;
        char msg[160];
        std::snprintf(msg, sizeof(msg), "%s at t = %g s of trial %d", stop_reason_ ? stop_reason_().c_str() : "stopped",
                      sim.time(), trial_ + 1);
        run_->failure_ = msg;
        break;
      }
      sim.endTrial();
    }
  } catch (const sim::SimulationError& e) {
    run_->failure_ = e.what();
  } catch (const core::ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    run_->failure_ = std::string("simulation failed: ") + e.what();
  }
  wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  appendDerived();
}

void Runner::appendDerived() {
  for (const DerivedColumn& d : plan_.derived) {
    if (d.own_law_only && !run_->exercise_controller_) continue;
    run_->log_.appendColumn(d.name, d.values(*run_));
    run_->units_[d.name] = d.unit;
  }
  // The log is now the schema the handles were resolved against.
  const std::vector<std::string>& columns = run_->log_.columns();
  for (const auto& handle : plan_.read_handles) {
    if (handle->index < 0 || static_cast<size_t>(handle->index) >= columns.size() || columns[handle->index] != handle->name) {
      throw std::logic_error(info_.name + ": the log column '" + handle->name + "' is not where its handle was resolved");
    }
  }
}

long Runner::pluginComputeAllocations() const {
  const auto* g = plugin_ ? dynamic_cast<const controllers::GuardedController*>(controller()) : nullptr;
  return g ? g->computeAllocations() : -1;
}

void Runner::requireOwnLawSignals(const sim::Recorder& schema) const {
  std::vector<std::string> names;
  for (const Plan::LawSignal& r : plan_.own_law_reads) names.push_back(r.column);
  // A law of one's own that says it implements the exercise's: what it does not publish is bad input.
  if (plugin_ != nullptr || selection_.factory != nullptr) {
    const std::vector<std::string>& have = schema.columns();
    for (const Plan::LawSignal& r : plan_.own_law_reads) {
      if (std::find(have.begin(), have.end(), r.column) != have.end()) continue;
      throw ParamError(run_->controller_name_ + " implements " + plan_.controller.name + ", whose checks read its signal '" +
                       r.column + "' (" + r.meaning + "): publish it in signals() with that name (core/controller.h), " +
                       "or declare no implements to be graded as another law");
    }
  }
  schema.requireColumns(names, info_.name + "'s checks or pictures of its own law");
}

long Runner::pluginComputeCalls() const {
  const auto* g = plugin_ ? dynamic_cast<const controllers::GuardedController*>(controller()) : nullptr;
  return g ? g->computeCalls() : 0;
}

void Runner::evaluate(Report& report) {
  noteJointLimits(report);
  // A plug-in's compute() that allocates is reported, not refused (core/plugin.h).
  if (const long n = pluginComputeAllocations(); n > 0) {
    report.note("the plug-in's compute() allocated on the heap " + std::to_string(n) + " times in " +
                std::to_string(pluginComputeCalls()) + " calls (it should not: allocate in configure())");
  }
  if (!run_->completed() && !plan_.assessment->evaluatesFailedRuns()) return;
  plan_.assessment->evaluate(*run_, report);
  evaluateByScope(report);
}

void Runner::evaluateByScope(Report& report) const {
  const std::vector<std::string>& own_checks = plan_.own_law_checks;
  const auto declared = [&own_checks](const std::string& name) {
    return std::find(own_checks.begin(), own_checks.end(), name) != own_checks.end();
  };
  for (const Check& c : report.checks()) {
    if (declared(c.name)) {
      throw std::logic_error(info_.name + ": evaluate() made the check '" + c.name +
                             "', which the plan declares a check of the exercise's own law (own_law_checks): make it in "
                             "evaluateOwnLaw()");
    }
  }
  const size_t before = report.checks().size();
  if (run_->exercise_controller_) {
    plan_.assessment->evaluateOwnLaw(*run_, report);
    for (size_t i = before; i < report.checks().size(); ++i) {
      if (!declared(report.checks()[i].name)) {
        throw std::logic_error(info_.name + ": evaluateOwnLaw() made the check '" + report.checks()[i].name +
                               "', which the plan does not declare in own_law_checks");
      }
    }
    return;
  }
  plan_.assessment->evaluateAnotherLaw(*run_, report);
  if (own_checks.empty()) return;
  const std::string law = plan_.controller.name.empty() && !plan_.trial_controllers.empty() ? plan_.trial_controllers.front().name
                                                                                          : plan_.controller.name;
  const std::string why = "a check of the exercise's own law (" + law + " with the exercise's values of its parameters), "
                          "whose closed form does not describe " + run_->controller_name_;
  for (const std::string& name : own_checks) report.notApplicable(name, why);
  const std::string count = std::to_string(own_checks.size()) + (own_checks.size() == 1 ? " check" : " checks");
  // A plug-in or a Python controller can say which law it is; a registered one is the law it is.
  const bool can_declare = plugin_ != nullptr || selection_.factory != nullptr;
  report.note(can_declare ? count + " of the exercise's own law do not apply; declare implements = \"" + law +
                                "\" to be graded as it"
                          : count + " of the exercise's own law (" + law + ") do not apply to " + run_->controller_name_);
}

// A joint that reaches its range's end meets MuJoCo's limit constraint, a force no closed form of
// the exercises has: say so, with the first time it happens.
void Runner::noteJointLimits(Report& report) const {
  const mjModel* m = run_->plant();
  const sim::Recorder& log = run_->log_;
  for (int j = 0; j < m->njnt; ++j) {
    const int type = m->jnt_type[j];
    if (!m->jnt_limited[j] || (type != mjJNT_HINGE && type != mjJNT_SLIDE)) continue;
    const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1], margin = 1e-6 * (hi - lo);
    const size_t c = log.column(run_->q_columns_[m->jnt_qposadr[j]]);
    for (size_t r = 0; r < log.rows(); ++r) {
      const double q = log.at(r, c);
      if (q <= lo + margin || q >= hi - margin) {
        char msg[256];
        std::snprintf(msg, sizeof(msg),
                      "joint '%s' reaches the end of its range [%g, %g] at t = %g s (trial %d): from there a limit "
                      "force acts that the exercise's closed forms do not include",
                      jointColumn(m, j).c_str(), lo, hi, log.at(r, 0), static_cast<int>(log.at(r, 1)));
        report.note(msg);
        break;
      }
    }
  }
}

Visuals Runner::visuals() const { return plan_.assessment->visuals(*run_); }

void Runner::markStoppedWhileFrozen(const std::string& reason) {
  interrupted_ = true;
  char at[96] = "before the first step";
  if (!run_->empty()) std::snprintf(at, sizeof(at), "after t = %g s of trial %d", run_->last().t(), run_->last().trial() + 1);
  run_->failure_ = reason + " " + at;
}

void Runner::markFailedWhileFrozen(const std::string& reason) {
  markStoppedWhileFrozen(reason);
  interrupted_ = false;
}

void Runner::setStopRequest(std::function<bool()> stop, std::function<std::string()> reason) {
  stop_ = std::move(stop);
  stop_reason_ = std::move(reason);
  if (run_->refiner_) run_->refiner_->setStopRequest(stop_, stop_reason_);  // its reruns heed it too
}

std::unique_ptr<Run> Runner::releaseRefinedRun() {
  if (interrupted_) throw StopRequested(run_->failure_);
  run_->refiner_.reset();  // a rerun is not refined again
  return std::move(run_);
}

nlohmann::json summaryJson(const Runner& runner, const Report& report) {
  const Run& run = runner.run();
  nlohmann::json s;
  s["scenario"] = runner.info().name;
  s["seed"] = runner.info().seed;
  s["robot"] = runner.info().robot;
  s["model"] = run.modelPath();
  s["model_file"] = run.modelFile();  // the file that was loaded (an installed robosim's own, or the source tree's)
  s["controller"] = runner.controllerName();
  // Which law ran: the exercise's own, or one picked with --controller; and its parameters.
  s["controller_source"] = runner.controllerName() == "none"                       ? "none"
                           : runner.exerciseController() && !runner.plugin() ? "exercise"
                                                                             : "--controller";
  s["controller_params"] = runner.controllerParams() ? paramsJson(*runner.controllerParams()) : nlohmann::json::object();
  // A plug-in (--controller FILE): which file, exactly, and what it did that a built-in law cannot.
  if (const controllers::ControllerPluginRecord* p = runner.plugin()) {
    const long allocations = runner.pluginComputeAllocations();
    s["plugin"] = {{"file", p->file},
                   {"name", p->name},
                   {"version", p->version},
                   {"sha256", p->sha256},
                   {"params", s["controller_params"]},
                   {"implements", p->implements},
                   {"graded_as", runner.exerciseController() ? "the exercise's own law (" + p->implements + ")" : "another law"},
                   {"compute_calls", runner.pluginComputeCalls()},
                   {"compute_allocations", allocations >= 0 ? nlohmann::json(allocations) : nlohmann::json(nullptr)}};
  }
  s["params"] = paramsJson(run.params());
  s["params"]["model"] = run.modelPath();  // the file loaded: a variant may pick another than the default
  // The parameters given on the command line (or a config file): the others are the exercise's data.
  s["params_set"] = run.params().setKeys();
  s["dt"] = run.settings().dt_s;
  s["duration"] = run.settings().duration_s;
  s["trials"] = run.trials();
  s["steps"] = runner.steps();
  s["wall_s"] = runner.wallSeconds();
  s["log_every"] = runner.costOptions().log_every;  // log.csv keeps every Nth step of a trial
  nlohmann::json f = nlohmann::json::object();
  if (!run.empty()) {
    const Row last = run.last();
    f["t"] = last.t();
    f["trial"] = last.trial() + 1;
    f["q"] = nlohmann::json::array();
    f["qd"] = nlohmann::json::array();
    for (const auto& c : run.qColumns()) f["q"].push_back(last[c]);
    for (const auto& c : run.qdColumns()) f["qd"].push_back(last[c]);
  }
  s["final"] = f;
  s["values"] = report.values();
  s["checks"] = nlohmann::json::array();
  for (const Check& c : report.checks()) s["checks"].push_back(c.toJson());
  s["counts"] = {{"passed", report.passed()}, {"failed", report.failed()}, {"skipped", report.skipped()}};
  s["notes"] = report.notes();
  s["units"] = run.units();
  return s;
}

}  // namespace robosim::scenarios
