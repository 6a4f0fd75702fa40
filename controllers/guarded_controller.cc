#include "controllers/guarded_controller.h"

#include <exception>
#include <stdexcept>

#include "controllers/plugin_gate.h"
#include "core/allocation_count.h"
#include "core/errors.h"

namespace robosim::controllers {

std::string currentExceptionText() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

namespace {

// Runs f; a throw becomes core::ConfigError "<who>: <call> threw: <what>".
// The plug-in's code runs outside the gate (plugin_gate.h): a watchdog may freeze the run meanwhile.
template <class F>
auto guarded(const std::string& who, const char* call, F&& f) -> decltype(f()) {
  const OutsideGate outside;
  try {
    return f();
  } catch (...) {
    throw core::ConfigError(who + ": " + call + " threw: " + currentExceptionText());
  }
}

}  // namespace

GuardedController::GuardedController(std::unique_ptr<core::Controller> inner, std::string who)
    : inner_(std::move(inner)), who_(std::move(who)) {
  if (!inner_) throw core::ConfigError(who_ + ": its factory returned no controller");
  core::Controller& c = *inner_;
  name_ = guarded(who_, "name()", [&] { return c.name(); });
  kind_ = guarded(who_, "commandKind()", [&] { return c.commandKind(); });
  request_ = guarded(who_, "request()", [&] { return c.request(); });
  state_ = guarded(who_, "state()", [&] { return c.state(); });
  signals_ = guarded(who_, "signals()", [&] { return c.signals(); });
  memory_ = guarded(who_, "memory()", [&] { return c.memory(); });
  breakpoints_ = guarded(who_, "breakpoints()", [&] { return c.breakpoints(); });
  if (name_.empty()) throw core::ConfigError(who_ + ": its controller's name() is empty");
}

void GuardedController::configure(const core::ModelTerms& model) {
  guarded(who_, "configure()", [&] { inner_->configure(model); });
  // What a controller states and publishes may depend on the model (its dofs' names): read again.
  core::Controller& c = *inner_;
  state_ = guarded(who_, "state()", [&] { return c.state(); });
  signals_ = guarded(who_, "signals()", [&] { return c.signals(); });
  memory_ = guarded(who_, "memory()", [&] { return c.memory(); });
  breakpoints_ = guarded(who_, "breakpoints()", [&] { return c.breakpoints(); });
}

void GuardedController::initialMemory(Eigen::Ref<Eigen::VectorXd> m0) const {
  guarded(who_, "initialMemory()", [&] { inner_->initialMemory(m0); });
}

void GuardedController::updateMemory(const core::Observation& last, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> memory) {
  try {
    const OutsideGate outside;
    inner_->updateMemory(last, x, memory);
  } catch (...) {
    throw std::runtime_error(who_ + ": updateMemory() threw: " + currentExceptionText());
  }
}

void GuardedController::reset(const core::Observation& first, Eigen::Ref<Eigen::VectorXd> x0) {
  guarded(who_, "reset()", [&] { inner_->reset(first, x0); });
}

void GuardedController::compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) {
  const Eigen::Index nu = out.command.value.size(), nx = out.state_dot.size(), ns = out.signals.size();
  const long before = core::allocationsOnThisThread();
  try {
    const OutsideGate outside;
    inner_->compute(obs, x, out);
  } catch (...) {
    failure_ = who_ + ": compute() threw: " + currentExceptionText();
    out.failure = failure_.c_str();
  }
  const long after = core::allocationsOnThisThread();
  ++calls_;
  if (before < 0 || after < 0) allocations_ = -1;
  else if (allocations_ >= 0) allocations_ += after - before;
  const auto size = [&](const char* what, Eigen::Index got, Eigen::Index want) {
    if (got != want) {
      throw core::ConfigError(who_ + ": compute() resized " + what + " to " + std::to_string(got) + " entries; the exercise has " +
                              std::to_string(want) + " (write into the vector it is given, do not assign another size)");
    }
  };
  size("the command", out.command.value.size(), nu);
  size("the state derivative", out.state_dot.size(), nx);
  size("the signals", out.signals.size(), ns);
}

void GuardedController::endTrial(const core::Observation& last, const Eigen::VectorXd& x) {
  try {
    const OutsideGate outside;
    inner_->endTrial(last, x);
  } catch (...) {
    throw std::runtime_error(who_ + ": endTrial() threw: " + currentExceptionText());
  }
}

}  // namespace robosim::controllers
