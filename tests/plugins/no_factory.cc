// Says it is a plug-in of the right interface version, but exports no factory.
#include "core/plugin.h"

extern "C" __attribute__((visibility("default"))) const int robosim_controller_plugin_abi =
    robosim::core::kControllerPluginAbi;
