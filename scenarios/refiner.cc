#include "scenarios/refiner.h"

#include <cmath>
#include <utility>

namespace robosim::scenarios {

Refiner::Refiner(std::shared_ptr<const Scenario> scenario, std::shared_ptr<const ParamSet> params, double duration_s,
                 double dt_s, int level, ControllerSelection controller, int trials, double max_steps)
    : scenario_(std::move(scenario)),
      params_(std::move(params)),
      duration_s_(duration_s),
      dt_s_(dt_s),
      level_(level),
      controller_(std::move(controller)),
      trials_(trials),
      max_steps_(max_steps) {}

void Refiner::setStopRequest(std::function<bool()> stop, std::function<std::string()> reason) {
  stop_ = std::move(stop);
  stop_reason_ = std::move(reason);
}

std::unique_ptr<Run> Refiner::rerun(int extra) const {
  const double steps = duration_s_ / (dt_s_ * std::ldexp(1.0, -(level_ + extra))) * trials_;
  if (steps > max_steps_) return nullptr;
  // Another plan() of the same scenario: the rerun's assessment and controllers are its own.
  Runner r(scenario_, *params_, duration_s_, dt_s_, level_ + extra, controller_);
  r.setStopRequest(stop_, stop_reason_);
  r.prepare();
  r.simulate();
  return r.releaseRefinedRun();
}

}  // namespace robosim::scenarios
