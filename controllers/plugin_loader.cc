#include "controllers/plugin_loader.h"

#include <dlfcn.h>
#include <openssl/evp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>

#include "controllers/guarded_controller.h"
#include "core/errors.h"
#include "core/plugin.h"

namespace robosim::controllers {
namespace fs = std::filesystem;

std::string sha256Of(const fs::path& file, const std::string& who) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::ConfigError(who + ": cannot be read");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) throw std::runtime_error("SHA-256 unavailable");
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof(buffer));
    if (in.gcount() > 0) EVP_DigestUpdate(ctx.get(), buffer, static_cast<size_t>(in.gcount()));
  }
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_DigestFinal_ex(ctx.get(), digest, &length);
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) {
    char two[3];
    std::snprintf(two, sizeof(two), "%02x", digest[i]);
    hex += two;
  }
  return hex;
}

namespace {

std::unique_ptr<ControllerPluginRecord> load(const fs::path& file, const std::string& given) {
  const std::string who = "controller plug-in '" + given + "'";
  // RTLD_LOCAL: two plug-ins may use the same names for their own code.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw core::ConfigError(who + " is not a shared library that can be loaded: " + (why ? why : "unknown reason"));
  }
  const auto* abi = static_cast<const int*>(dlsym(handle, "robosim_controller_plugin_abi"));
  const auto entry = reinterpret_cast<void (*)(core::ControllerPlugin*)>(dlsym(handle, "robosim_controller_plugin"));
  if (!abi || !entry) {
    dlclose(handle);
    throw core::ConfigError(who + " is not a robosim controller plug-in: it exports no " +
                            (abi ? "robosim_controller_plugin" : "robosim_controller_plugin_abi") +
                            " (write ROBOSIM_CONTROLLER_PLUGIN(describe) in it, see core/plugin.h)");
  }
  if (*abi != core::kControllerPluginAbi) {
    const int theirs = *abi;
    dlclose(handle);
    throw core::ConfigError(who + " was built for plug-in interface version " + std::to_string(theirs) +
                            "; this robosim has version " + std::to_string(core::kControllerPluginAbi) +
                            ": rebuild it against this robosim's headers");
  }
  // Never closed from here on: its code may run until the process ends.
  core::ControllerPlugin plugin;
  try {
    entry(&plugin);
  } catch (...) {
    throw core::ConfigError(who + ": robosim_controller_plugin() threw: " + currentExceptionText());
  }
  if (plugin.name.empty()) throw core::ConfigError(who + " gives no name (ControllerPlugin::name)");
  if (!plugin.make) throw core::ConfigError(who + " gives no factory (ControllerPlugin::make)");
  for (const auto& spec : plugin.params) {
    if (const std::string problem = core::specProblem(spec); !problem.empty()) throw core::ConfigError(who + ": its " + problem);
  }
  if (!plugin.implements.empty()) {
    bool known = false;
    for (const auto& f : controllerRegistry()) known = known || f.name == plugin.implements;
    if (!known) {
      throw core::ConfigError(who + " says it implements '" + plugin.implements +
                              "', which is no registered law (robosim NAME --list-params lists them)");
    }
  }
  auto r = std::make_unique<ControllerPluginRecord>();
  r->file = file.string();
  r->name = plugin.name;
  r->version = plugin.version;
  r->sha256 = sha256Of(file, who);
  r->implements = plugin.implements;
  r->factory.name = plugin.name;
  r->factory.description = plugin.description.empty() ? "a controller plug-in (" + file.filename().string() + ")" : plugin.description;
  r->factory.params = plugin.params;
  const auto make = plugin.make;
  const std::string guard_name = "controller plug-in '" + file.filename().string() + "'";
  r->factory.make = [make, who, guard_name](const core::Task& task, const core::ParamSet& params) {
    std::unique_ptr<core::Controller> c;
    try {
      c = make(task, params);
    } catch (const core::ConfigError& e) {
      throw core::ConfigError(who + ": " + e.what());
    } catch (...) {
      throw core::ConfigError(who + ": its factory threw: " + currentExceptionText());
    }
    return std::unique_ptr<core::Controller>(std::make_unique<GuardedController>(std::move(c), guard_name));
  };
  return r;
}

}  // namespace

bool isPluginPath(const std::string& controller) {
  const std::string so = ".so";
  return controller.find('/') != std::string::npos ||
         (controller.size() > so.size() && controller.compare(controller.size() - so.size(), so.size(), so) == 0);
}

std::string pluginFile(const std::string& path, const std::string& who) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw core::ConfigError(who + " not found");
  if (fs::is_directory(path, ec)) throw core::ConfigError(who + " is a folder, not a shared library");
  if (!fs::is_regular_file(path, ec)) throw core::ConfigError(who + " is not a regular file");
  return fs::weakly_canonical(fs::absolute(path), ec).string();
}

const ControllerPluginRecord& loadControllerPlugin(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<ControllerPluginRecord>> loaded;
  const fs::path file = pluginFile(path, "controller plug-in '" + path + "'");
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = loaded[file.string()];
  if (!slot) slot = load(file, path);
  return *slot;
}

}  // namespace robosim::controllers
