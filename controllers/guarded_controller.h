// A plug-in's controller as the simulation sees it: every call into the plug-in is guarded, so that
// a plug-in's failure is bad input or a simulation failure, never a crash of ours (core/plugin.h):
//   - name, command kind and request are read once, at construction, state, signals and breakpoints
//     then and again after configure() (they may name the model's dofs);
//     a throw there or from configure() or reset() becomes core::ConfigError (exit 2) naming the
//     plug-in's file and the call;
//   - a throw from compute() becomes ControllerOutput::failure (a simulation failure, exit 3), and
//     one from endTrial() a std::runtime_error, which ends the run the same way;
//   - a compute() that resizes the command, the state derivative or the signals is refused as
//     core::ConfigError (its sizes do not fit the exercise);
//   - the heap allocations made inside compute() are counted (core/allocation_count.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/controller.h"

namespace robosim::controllers {

class GuardedController : public core::Controller {
 public:
  // `who` names the plug-in in messages ("plug-in 'libmine.so'"). Throws core::ConfigError.
  GuardedController(std::unique_ptr<core::Controller> inner, std::string who);

  std::string name() const override { return name_; }
  core::CommandKind commandKind() const override { return kind_; }
  core::ObservationRequest request() const override { return request_; }
  void configure(const core::ModelTerms& model) override;
  std::vector<core::SignalSpec> state() const override { return state_; }
  std::vector<core::SignalSpec> signals() const override { return signals_; }
  std::vector<core::SignalSpec> memory() const override { return memory_; }
  void initialMemory(Eigen::Ref<Eigen::VectorXd> m0) const override;
  void updateMemory(const core::Observation& last, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> memory) override;
  std::vector<double> breakpoints() const override { return breakpoints_; }
  void reset(const core::Observation& first, Eigen::Ref<Eigen::VectorXd> x0) override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override;
  void endTrial(const core::Observation& last, const Eigen::VectorXd& x) override;

  // Heap allocations counted inside compute() (-1: the process counts none), and the calls made.
  long computeAllocations() const { return allocations_; }
  long computeCalls() const { return calls_; }

 private:
  std::unique_ptr<core::Controller> inner_;
  std::string who_;
  std::string name_;
  core::CommandKind kind_ = core::CommandKind::kTorque;
  core::ObservationRequest request_;
  std::vector<core::SignalSpec> state_, signals_, memory_;
  std::vector<double> breakpoints_;
  std::string failure_;  // the message ControllerOutput::failure points at
  long allocations_ = 0, calls_ = 0;
};

// What an exception in flight says: its what(), or that it is not a std::exception. Call in a catch.
std::string currentExceptionText();

}  // namespace robosim::controllers
