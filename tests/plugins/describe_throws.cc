// A plug-in whose description throws (something that is not a std::exception).
#include "core/plugin.h"

namespace {
robosim::core::ControllerPlugin describe() { throw 7; }
}  // namespace

ROBOSIM_CONTROLLER_PLUGIN(describe)
