// Closed-loop stepping of a MuJoCo plant under a core::Controller, in trials.
//
// The simulation owns the integrator: at every stage it runs MuJoCo's position, velocity and
// (for torque control) acceleration stages on the plant, with its sensors, evaluates the
// controller there, and integrates [q, q̇, act, x_c] together with Euler (MuJoCo's
// semi-implicit one) or classical RK4, so stateful controllers keep the scheme's order.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "core/controller.h"
#include "core/model_terms.h"
#include "sim/actuation.h"
#include "sim/model_loader.h"

namespace robosim::sim {

// Divergence, or a controller that cannot act (singularity). Exit code 3.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Integrator { kEuler, kRK4 };
// continuous: the controller is evaluated at every integrator stage, so RK4 integrates the true
// closed-loop ODE. sampled: evaluated every control_period_s, command and ẋ_c held in between
// (zero-order hold, like hardware; x_c then advances by rectangles).
enum class ControlTiming { kContinuous, kSampled };
// ideal: the plant follows a joint-velocity command exactly (q integrated here, MuJoCo gives the
// kinematics). servo: a computed-torque velocity loop on the plant's full dynamic model.
enum class VelocityRealization { kIdeal, kServo };

struct SimulationOptions {
  double dt_s = 1e-3;
  Integrator integrator = Integrator::kRK4;
  ControlTiming timing = ControlTiming::kContinuous;
  double control_period_s = 0;  // sampled only; a whole multiple of dt_s; 0 means dt_s
  VelocityRealization velocity = VelocityRealization::kIdeal;
  double servo_gain_per_s = 200;  // Kv of tau = M Kv (qd_cmd - qd) + c + g
  // Joints the plant can actuate; empty: those with a motor, or all if the model has none.
  std::vector<std::string> actuated_joints;
  // Times [s] where the loop's right-hand side jumps, besides the controller's own breakpoints.
  // In continuous timing a step spanning one is split there, so RK4 keeps its accuracy; the
  // logged grid stays at multiples of dt.
  std::vector<double> breakpoints_s;
};

// What the recorder sees at each logged instant: the start of every step, and the end of a trial.
struct Sample {
  int trial;                        // 0-based
  double t;                         // [s] within the trial
  const mjModel* plant;
  const mjData* data;               // the plant at t: position and velocity stages valid
  const core::Command& command;     // applied from t on
  const Eigen::VectorXd& signals;   // the controller's published signals at t
  const Eigen::VectorXd& state;     // x_c(t)
  const Eigen::VectorXd& memory;    // the controller's memory of the earlier trials (this trial's)
};

class Simulation {
 public:
  using Hook = std::function<void(const Sample&)>;

  // plant: the bound model, frozen (not owned, never written: one model may be shared by threads).
  // The simulation steps a working copy of its own, whose opt.timestep it sets to each step's (or
  // sub-interval's) length before MuJoCo integrates, since MuJoCo 2.2 reads the step from the model
  // (mj_Euler, the constraints' reference safety). controller_model: the model of the controller's
  // terms, nullptr = the plant's own. Calls controller.configure(). Throws core::ModelError,
  // core::ConfigError or std::invalid_argument for bad input.
  Simulation(const mjModel* plant, const mjModel* controller_model, core::Controller& controller,
             SimulationOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void setHook(Hook hook) { hook_ = std::move(hook); }

  // The controller's declared memory (core::Controller::memory()): this trial's, or after a trial
  // the next one's. setMemory() restores one between trials (a trial run again from where it was);
  // throws std::invalid_argument for another size.
  const Eigen::VectorXd& memory() const { return memory_; }
  void setMemory(const Eigen::VectorXd& memory);

  // Starts the next trial at time 0 from q0 (nq), qd0 (nv): controller.reset() sets x_c(0).
  void startTrial(const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0);
  // Advances one dt. Throws SimulationError on divergence or controller failure; the samples
  // already recorded stay valid (the last one is the last finite state).
  void step();
  // Evaluates the final instant (a sample, no integration), then controller.endTrial().
  void endTrial();

  double time() const { return d_->time; }
  int trial() const { return trial_; }
  long steps() const { return steps_; }  // in the current trial
  const mjModel* plant() const { return bound_; }
  const mjData* data() const { return d_.get(); }
  const core::ModelTerms& controllerTerms() const { return *terms_; }
  const core::Controller& controller() const { return controller_; }
  const Eigen::VectorXd& controllerState() const { return x_; }
  const std::vector<bool>& actuated() const { return actuation_.actuated(); }
  const std::vector<double>& breakpoints() const { return breakpoints_; }

 private:
  struct Derivative {  // of the integrated state at one stage
    Eigen::VectorXd qvel, qacc, act_dot, x_dot;  // (nv), (nv), (na), (nx)
  };
  void evaluateStage(double t, bool controller_due, bool dynamics);
  void fillObservation(double t);
  void runController(double t);
  void throwIfFailed() const;
  void actuate();
  void eulerStep(double t0, double h, bool first, bool dynamics);
  void rk4Step(double t0, double h, bool stage4_left_limit, bool first, bool dynamics);
  void record();
  void checkHealth();
  bool dynamicsMode() const;
  bool controllerDue(bool first_stage) const;
  double breakpointNear(double t) const;  // the breakpoint within 1e-9 dt of t, or NaN

  // The step size of the working copy's next MuJoCo integration [s]: the one write to a model.
  void setStepSize(double h_s) { m_->opt.timestep = h_s; }

  const mjModel* bound_;  // the frozen plant
  ModelPtr stepped_;      // its working copy, owned: only opt.timestep differs, set per step
  mjModel* m_;            // stepped_.get()
  DataPtr d_;
  const mjModel* cm_;
  core::Controller& controller_;
  SimulationOptions opt_;
  core::ObservationRequest request_;
  bool shared_terms_;  // the controller's terms read from the plant's own data
  std::unique_ptr<core::ModelTerms> terms_;
  Actuation actuation_;
  std::vector<int> sensor_ids_;
  Hook hook_;

  core::Observation obs_;
  core::ControllerOutput out_;
  Eigen::VectorXd x_;        // (nx) controller state at the current time
  Eigen::VectorXd x_stage_;  // (nx) controller state of the stage being evaluated
  Eigen::VectorXd memory_;   // (memory().size()) the controller's memory of the earlier trials
  Eigen::VectorXd tau_, acc_;  // (nv) servo scratch
  // Integrator scratch: the state at the interval's start, and the stages' derivatives.
  Eigen::VectorXd qpos0_, qvel0_, act0_, x0_, vbar_;
  Derivative k_[4];
  std::vector<double> breakpoints_;
  int trial_ = -1;
  bool trial_open_ = false;
  long steps_ = 0;
  long steps_per_sample_ = 1;
  bool sample_due_ = true;
  const char* failure_ = nullptr;
  std::string failure_detail_;
};

}  // namespace robosim::sim
