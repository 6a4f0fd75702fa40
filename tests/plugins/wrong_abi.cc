// A plug-in of another interface version, as if built against another robosim's headers: the loader
// refuses it before calling its factory, whose argument it could not know the layout of.
extern "C" __attribute__((visibility("default"))) const int robosim_controller_plugin_abi = 42;
extern "C" __attribute__((visibility("default"))) void robosim_controller_plugin(void*) {}
