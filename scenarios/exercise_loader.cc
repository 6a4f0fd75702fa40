#include "scenarios/exercise_loader.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "controllers/guarded_controller.h"
#include "controllers/plugin_loader.h"
#include "core/errors.h"
#include "scenarios/exercise_plugin.h"
#include "sim/model_loader.h"

namespace robosim::scenarios {
namespace fs = std::filesystem;

namespace {

// A scenario whose relative model files are found under one folder; everything else its own.
class RelocatedScenario : public Scenario {
 public:
  RelocatedScenario(std::unique_ptr<Scenario> inner, fs::path dir) : inner_(std::move(inner)), dir_(std::move(dir)) {}
  ScenarioInfo info() const override {
    ScenarioInfo i = inner_->info();
    i.model = under(i.model);
    if (i.controller_model != "plant") i.controller_model = under(i.controller_model);
    return i;
  }
  std::vector<ParamSpec> params() const override { return inner_->params(); }
  std::vector<Binding> bindings(const ParamSet& params) const override { return inner_->bindings(params); }
  std::string defaultModel(const ParamSet& params) const override { return under(inner_->defaultModel(params)); }
  Plan plan(const Setup& setup) const override { return inner_->plan(setup); }

 private:
  // Beside the exercise, else among robosim's own models (models/mass_pulley_rigid.xml), else beside
  // the exercise again (where the error then says it was looked for).
  std::string under(const std::string& path) const {
    if (path.empty() || fs::path(path).is_absolute()) return path;
    const fs::path beside = (dir_ / path).lexically_normal();
    std::error_code ec;
    if (fs::exists(beside, ec)) return beside.string();
    const std::string own = sim::robosimOwnFile(path);
    return own.empty() ? beside.string() : own;
  }
  std::unique_ptr<Scenario> inner_;
  fs::path dir_;
};

std::unique_ptr<ScenarioEntry> load(const fs::path& file, const std::string& given) {
  const std::string who = "exercise plug-in '" + given + "'";
  // RTLD_LOCAL: two plug-ins may use the same names for their own code.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw core::ConfigError(who + " is not a shared library that can be loaded: " + (why ? why : "unknown reason"));
  }
  const auto* abi = static_cast<const int*>(dlsym(handle, "robosim_exercise_plugin_abi"));
  const auto entry = reinterpret_cast<void (*)(ExercisePlugin*)>(dlsym(handle, "robosim_exercise_plugin"));
  if (!abi || !entry) {
    const bool controller = dlsym(handle, "robosim_controller_plugin") != nullptr;
    dlclose(handle);
    throw core::ConfigError(who + " is not a robosim exercise plug-in: it exports no " +
                            (abi ? "robosim_exercise_plugin" : "robosim_exercise_plugin_abi") +
                            (controller ? " (it is a controller plug-in: run it with --controller on an exercise)"
                                        : " (write ROBOSIM_EXERCISE_PLUGIN(name, factory) in it, see scenarios/exercise_plugin.h)"));
  }
  if (*abi != kExercisePluginAbi) {
    const int theirs = *abi;
    dlclose(handle);
    throw core::ConfigError(who + " was built for exercise interface version " + std::to_string(theirs) +
                            "; this robosim has version " + std::to_string(kExercisePluginAbi) +
                            ": rebuild it against this robosim's headers");
  }
  // Never closed from here on: its code may run until the process ends.
  ExercisePlugin plugin;
  try {
    entry(&plugin);
  } catch (...) {
    throw core::ConfigError(who + ": robosim_exercise_plugin() threw: " + controllers::currentExceptionText());
  }
  if (plugin.name.empty()) throw core::ConfigError(who + " gives no name (ExercisePlugin::name)");
  if (!plugin.make) throw core::ConfigError(who + " gives no factory (ExercisePlugin::make)");
  const fs::path model_dir = (file.parent_path() / plugin.model_dir).lexically_normal();
  const auto make = plugin.make;
  auto e = std::make_unique<ScenarioEntry>();
  e->name = plugin.name;
  e->file = file.string();
  e->version = plugin.version;
  e->sha256 = controllers::sha256Of(file, who);
  e->make = [make, model_dir, who]() -> std::unique_ptr<Scenario> {
    std::unique_ptr<Scenario> s;
    try {
      s = make();
    } catch (...) {
      throw core::ConfigError(who + ": its factory threw: " + controllers::currentExceptionText());
    }
    if (!s) throw core::ConfigError(who + ": its factory returned no scenario");
    return relocatedScenario(std::move(s), model_dir.string());
  };
  // Made once here, so that a factory or info() that throws is refused before anything else.
  ScenarioInfo info;
  try {
    info = e->make()->info();
  } catch (const core::ConfigError&) {
    throw;
  } catch (...) {
    throw core::ConfigError(who + ": its scenario's info() threw: " + controllers::currentExceptionText());
  }
  if (info.name != plugin.name) {
    throw core::ConfigError(who + " is named '" + plugin.name + "' but its scenario's info().name is '" + info.name + "'");
  }
  return e;
}

}  // namespace

bool isExercisePath(const std::string& name) { return controllers::isPluginPath(name); }

std::unique_ptr<Scenario> relocatedScenario(std::unique_ptr<Scenario> scenario, const std::string& model_dir) {
  return std::make_unique<RelocatedScenario>(std::move(scenario), fs::path(model_dir));
}

const ScenarioEntry& loadExercisePlugin(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<ScenarioEntry>> loaded;
  const fs::path file = controllers::pluginFile(path, "exercise plug-in '" + path + "'");
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = loaded[file.string()];
  if (!slot) slot = load(file, path);
  return *slot;
}

}  // namespace robosim::scenarios
