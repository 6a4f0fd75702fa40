// A plug-in of another interface version (as if built against another robosim's headers).
#include "core/plugin.h"

extern "C" __attribute__((visibility("default"))) const int robosim_controller_plugin_abi =
    robosim::core::kControllerPluginAbi + 41;
extern "C" __attribute__((visibility("default"))) void robosim_controller_plugin(robosim::core::ControllerPlugin* out) {
  out->name = "wrong_abi";
}
