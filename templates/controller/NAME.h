// @NAME@: a joint PID, u = KP e + KD e' + KI z with z' = e (the integral as integrated state),
// e = q_d - q, on the joints the exercise regulates. A starting point: change compute() to your law,
// keep the contract.
//
// The contract (robosim's core/controller.h; core/plugin.h for the plug-in): robosim calls
//   the factory (make, in @NAME@.cc)  once per run, with the exercise's task and your parameters
//   request()    then, once: the frames and sensors your observation must carry
//   configure()  once, with the controller model: check it (sizes, joints) and allocate
//   state(), signals()  after configure(): your integrated state and the signals you log
//   reset()      at the start of each trial: your state's initial value
//   compute()    at every control evaluation (every RK4 stage): the command, your state's
//                derivative and your signals; without allocating
//   endTrial()   after each trial (an iterative law updates its memory here)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/plugin.h"

namespace @NAME@ {

class @CLASS@ : public robosim::core::Controller {
 public:
  // The exercise's task (its joint reference) and the gains, one per regulated joint.
  @CLASS@(const robosim::core::Task& task, Eigen::VectorXd kp, Eigen::VectorXd kd, Eigen::VectorXd ki);

  // The name summary.json, the report and the messages show.
  std::string name() const override { return "@NAME@"; }
  // What the plant takes: joint torques/forces (kTorque) or joint velocities (kJointVelocity).
  // It must be the exercise's: robosim refuses a controller of the other kind (exit 2).
  robosim::core::CommandKind commandKind() const override { return robosim::core::CommandKind::kTorque; }
  // The sites/bodies whose pose and Jacobian you read (obs.model->frame(i)) and the plant's sensors
  // (obs.sensors[i]); fixed by the parameters. This law needs none.
  robosim::core::ObservationRequest request() const override { return {}; }
  // Check that the model fits (throw robosim::core::ConfigError saying what does not: exit 2) and
  // size everything compute() uses, so that compute() never allocates.
  void configure(const robosim::core::ModelTerms& model) override;
  // Your continuous state x_c (integrated with the plant's, by the same RK4 or Euler): name, unit,
  // meaning, one entry each. Here z_<joint>, the integral of the error.
  std::vector<robosim::core::SignalSpec> state() const override;
  // The signals you publish for the log and the plots (never for grading): e_<joint>.
  std::vector<robosim::core::SignalSpec> signals() const override;
  // x_c(0) at the start of each trial (first: the plant's first observation).
  void reset(const robosim::core::Observation& first, Eigen::Ref<Eigen::VectorXd> x0) override;
  // The law. obs: t, q, q', sensors, and obs.model (M, c, g, passive forces, the requested frames) of
  // the controller model at this state; x: your state. Write out.command.value (one entry per dof,
  // 0 on passive dofs), out.state_dot and out.signals (sized already: write into them, do not resize).
  // Cannot act (a singularity)? Set out.failure to a static string: the run stops (exit 3).
  void compute(const robosim::core::Observation& obs, const Eigen::VectorXd& x,
               robosim::core::ControllerOutput& out) override;
  // After each trial, the last observation and state (an iterative law learns here).
  void endTrial(const robosim::core::Observation& last, const Eigen::VectorXd& x) override;

 private:
  robosim::core::Task task_;
  Eigen::VectorXd kp_, kd_, ki_;
  std::vector<int> dofs_;                   // the regulated joints' dofs, from configure()
  std::vector<std::string> units_;          // "m" or "rad" per regulated joint
  Eigen::VectorXd q_d_, qd_d_, qdd_d_;      // the reference at t, sized in the constructor
};

// The plug-in's description: its name, version, parameters and factory (what --list-params shows).
robosim::core::ControllerPlugin describe();

}  // namespace @NAME@
