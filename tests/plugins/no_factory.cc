// Says it is a plug-in (the interface version robosim has), but exports no factory. (No robosim
// header: the loader must refuse it before it could read any robosim type.)
extern "C" __attribute__((visibility("default"))) const int robosim_controller_plugin_abi = 2;
