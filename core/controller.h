// The controller contract (v2). A controller is a plug-in that knows nothing of the scenario
// running it. Its lifecycle:
//
//   construct(params)   validates its parameters struct; throws ConfigError (expected vs got)
//   request()           the frames, sensors and model products its observation must carry
//   configure(model)    once, before the first trial: checks the model (sizes, joints, actuated
//                       dofs) and allocates; throws ConfigError
//   reset(first, x0)    at the start of each trial: sets the initial continuous state x_c(0)
//   compute(obs, x, out) at every control evaluation (every RK4 stage in continuous timing):
//                       the command, ẋ_c = f(t, obs, x_c) and the published signals; must not allocate
//   endTrial(last, x)   at the end of each trial
//   updateMemory(last, x, memory)  then: an iterative scheme updates its declared memory of the
//                       earlier trials (memory(): named, held and logged by the simulation, restorable)
//
// The simulation integrates [q, q̇, act, x_c] together with the same scheme (Euler or RK4; act:
// MuJoCo's actuator activations), so every stage sees a consistent x_c and a stateful controller
// keeps the integrator's order.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/command.h"
#include "core/model_terms.h"
#include "core/observation.h"

namespace robosim::core {

// A named quantity a controller publishes or integrates; logged as a column.
struct SignalSpec {
  std::string name;     // column name, e.g. "e_theta"
  std::string unit;     // e.g. "m", "N", "rad/s"
  std::string meaning;  // one line
};

// Everything one compute() writes. Sized by the simulation after configure().
struct ControllerOutput {
  Command command;            // (nv)
  Eigen::VectorXd state_dot;  // (state().size()) ẋ_c
  Eigen::VectorXd signals;    // (signals().size()) published values, in signals() order
  // Non-null when the controller cannot act (e.g. a singular Jacobian): a static string, so that
  // compute() need not allocate. The simulation stops with a simulation failure (exit code 3).
  const char* failure = nullptr;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual CommandKind commandKind() const = 0;
  virtual ObservationRequest request() const { return {}; }
  virtual void configure(const ModelTerms& model) = 0;
  // The continuous state x_c, one entry each (empty: stateless).
  virtual std::vector<SignalSpec> state() const { return {}; }
  // The memory carried from one trial to the next (an iterative scheme's learned feedforward), one
  // entry each (empty: none). The simulation holds it, not the controller, so that a controller's whole
  // state is what it declares: x_c within a trial, this memory across trials. It is read in compute()
  // as obs.memory, logged as columns (constant within a trial), changed only by updateMemory() at a
  // trial's end, and restorable (sim::Simulation::setMemory: a trial run again from a given memory).
  virtual std::vector<SignalSpec> memory() const { return {}; }
  // The memory before the first trial (default zeros). (memory().size())
  virtual void initialMemory(Eigen::Ref<Eigen::VectorXd> m0) const { m0.setZero(); }
  virtual std::vector<SignalSpec> signals() const { return {}; }
  // Times [s] where the controller's reference jumps in acceleration (see Reference::breakpoints).
  virtual std::vector<double> breakpoints() const { return {}; }
  virtual void reset(const Observation& first, Eigen::Ref<Eigen::VectorXd> x0) {
    (void)first;
    x0.setZero();
  }
  virtual void compute(const Observation& obs, const Eigen::VectorXd& x, ControllerOutput& out) = 0;
  virtual void endTrial(const Observation& last, const Eigen::VectorXd& x) {
    (void)last;
    (void)x;
  }
  // After endTrial(): the memory for the next trial from this one's end (default: unchanged).
  virtual void updateMemory(const Observation& last, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> memory) {
    (void)last;
    (void)x;
    (void)memory;
  }
};

}  // namespace robosim::core
