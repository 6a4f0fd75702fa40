// Closed-loop stepping of a MuJoCo plant under a Controller.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "controllers/controller.h"
#include "sim/model_loader.h"
#include "sim/model_terms.h"

namespace robosim::sim {

// Divergence, or a controller that cannot act (singularity). Exit code 3.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Integrator { kEuler, kRK4 };
// continuous: the controller is evaluated at every integrator stage (mjcb_control), so
// RK4 integrates the true closed-loop ODE. sampled: zero-order hold at control_period_s.
enum class ControlTiming { kContinuous, kSampled };
// ideal: the plant follows a joint-velocity command exactly (q integrated here, MuJoCo
// gives the kinematics). servo: an inner torque loop on the full dynamic model.
enum class VelocityRealization { kIdeal, kServo };

struct SimulationOptions {
  double dt_s = 1e-3;
  Integrator integrator = Integrator::kRK4;
  ControlTiming timing = ControlTiming::kContinuous;
  double control_period_s = 0;  // sampled only; 0 means dt_s; a whole multiple of dt_s
  VelocityRealization velocity = VelocityRealization::kIdeal;
  double servo_gain_per_s = 200;  // Kv of tau = M Kv (qd_cmd - qd) + c + g
};

class Simulation {
 public:
  // Called once per step with the plant at the step's start state (derived quantities
  // valid) and the command applied from there; and once by finish() at the end state.
  using StepHook = std::function<void(const mjModel* m, const mjData* d, const controllers::Command& cmd)>;

  // plant: stepped model (not owned; its opt.timestep/integrator are set from options).
  // Torque commands drive the plant's motors when every dof has one, else qfrc_applied.
  // controller_model: model for the controller's terms; nullptr = the plant's own.
  // point: site or body whose position/Jacobian the controller model provides.
  Simulation(mjModel* plant, const mjModel* controller_model, const std::string& point,
             controllers::Controller& controller, const SimulationOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  void setStepHook(StepHook hook) { hook_ = std::move(hook); }
  // Times [s] where the closed loop's right-hand side jumps (a reference acceleration
  // switching). In continuous torque control a step that spans one is split there, so
  // RK4 keeps its accuracy; the logged grid stays at multiples of dt.
  void setBreakpoints(std::vector<double> times_s);

  // Sets q (nq), qd (nv), time 0, and resets the controller.
  void reset(const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0);
  // Advances one dt. Throws SimulationError on divergence or controller failure.
  void step();
  // Evaluates the final state (hook and command at the end time); no integration.
  void finish();

  double time() const { return d_->time; }
  const mjModel* plant() const { return m_; }
  const mjData* data() const { return d_.get(); }
  const controllers::Command& command() const { return cmd_; }
  long steps() const { return steps_; }

  // Entry point of the global mjcb_control dispatcher (public for it only).
  void onControl(const mjModel* m, mjData* d);

 private:
  void evaluateController(mjData* d);
  void applyTorque(mjData* d);
  void stepIdealVelocity();
  void stepDynamics();
  double breakpointNear(double t) const;  // the breakpoint within 1e-9 dt of t, or NaN
  void evaluateAtKinematicState(double t, const mjtNum* q);
  void checkHealth();
  void mapMotorActuators();

  mjModel* m_;
  DataPtr d_;
  const mjModel* cm_;
  bool shared_terms_;
  std::unique_ptr<ModelTerms> terms_;        // controller-model terms
  std::unique_ptr<ModelTerms> plant_terms_;  // for the velocity servo's inner loop
  controllers::Controller& controller_;
  SimulationOptions opt_;
  StepHook hook_;
  controllers::Observation obs_;
  controllers::Command cmd_;
  Eigen::VectorXd tau_, servo_acc_;  // (nv) servo torque and its acceleration demand
  long steps_ = 0;
  long steps_per_sample_ = 1;
  bool at_step_start_ = false;
  bool sample_due_ = true;
  std::string failure_;
  // ideal-velocity RK4 scratch (nv) and state copy (nq)
  Eigen::VectorXd k_[4], q_stage_;
  int warnings_at_start_ = 0;
  std::vector<double> breakpoints_;
  // Torque actuation through the model's motors when every dof has exactly one (joint
  // transmission, fixed gain, no bias or dynamics): ctrl = tau / (gain * gear).
  // Empty: torques go to qfrc_applied.
  std::vector<int> dof_actuator_;          // (nv) actuator of each dof
  std::vector<double> dof_torque_per_ctrl_;  // (nv) gain * gear
  int stage_ = 0;                 // integrator stage within the current (sub)step
  double last_stage_time_ = NAN;  // RK4 stage 4 evaluates here: left limit at a breakpoint
};

}  // namespace robosim::sim
