// A plug-in that says it implements a law robosim does not have.
#include <memory>

#include "core/plugin.h"

namespace {
robosim::core::ControllerPlugin describe() {
  robosim::core::ControllerPlugin p;
  p.name = "not_a_law";
  p.make = [](const robosim::core::Task&, const robosim::core::ParamSet&) -> std::unique_ptr<robosim::core::Controller> {
    return nullptr;
  };
  p.implements = "no_such_law";
  return p;
}
}  // namespace

ROBOSIM_CONTROLLER_PLUGIN(describe)
