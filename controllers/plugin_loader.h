// Loading a controller plug-in (core/plugin.h) named by --controller: the shared library is opened,
// its interface version and factory checked, and its factory offered as any registered controller's
// (controllers/registry.h), building GuardedControllers. Every problem is core::ConfigError (bad
// input, exit 2) with the file and what is wrong: not found, not a shared library, not a plug-in, of
// another interface version, a factory that throws or describes nothing usable.
#pragma once

#include <filesystem>
#include <string>

#include "controllers/registry.h"

namespace robosim::controllers {

struct ControllerPluginRecord {
  std::string file;     // the library's absolute path
  std::string name;     // the plug-in's (its ControllerPlugin::name)
  std::string version;  // its version string
  std::string sha256;   // of the file's bytes, lower-case hex
  std::string implements;  // the registered law it re-implements (ControllerPlugin::implements), or empty
  ControllerFactory factory;
};

// The SHA-256 of a file's bytes, lower-case hex (a plug-in's record). Throws core::ConfigError naming
// `who` when the file cannot be read.
std::string sha256Of(const std::filesystem::path& file, const std::string& who);

// True when `controller` names a file rather than a registered controller: it holds a '/' or ends
// with ".so" (a library in the working directory is ./libmine.so).
bool isPluginPath(const std::string& controller);
// The plug-in file at `path`, absolute and canonical, checked to be a regular file; core::ConfigError
// naming `who` ("controller plug-in 'x.so'") otherwise. Every plug-in loader's first step.
std::string pluginFile(const std::string& path, const std::string& who);

// Loads the plug-in at `path` once per process (later calls return the same record; the library
// stays loaded until the process ends). Throws core::ConfigError.
const ControllerPluginRecord& loadControllerPlugin(const std::string& path);

}  // namespace robosim::controllers
