#include "app/run_request.h"

#include <cstdio>

#include <CLI/CLI.hpp>

#include "app/time_options.h"
#include "scenarios/config_file.h"

namespace robosim::app {

namespace {

std::string seconds(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

void addRunRequestOptions(CLI::App& app, RunRequest& r, const scenarios::ScenarioInfo* info, const std::string& scope) {
  // An option given as "" is refused, not taken as absent (a script's unset variable).
  const auto notEmpty = [&r](const char* name) {
    return [&r, name](const std::string& v) {
      if (v.empty() && r.empty_option.empty()) r.empty_option = name;
    };
  };
  // Each repeatable option takes one value per occurrence (--set A=1 --set B=2), so that a name may
  // follow it anywhere.
  app.add_option("--set", r.sets, "override a parameter" + scope + ", KEY=VALUE; vectors as comma lists (--set q0=0,2); repeatable")
      ->allow_extra_args(false);
  app.add_option("--config", r.config, "read parameters" + scope + " from a YAML file (same keys); --set wins over it")
      ->each(notEmpty("--config"));
  app.add_option("--controller", r.controller,
                 "run another registered controller on the exercise" + scope + ", or a plug-in's shared library (a path: "
                 "./libmine.so); default: the exercise's own law; --list-params lists its parameters")
      ->each(notEmpty("--controller"));
  app.add_option("--controller-set", r.controller_sets,
                 "set a parameter of the controller, KEY=VALUE (a per-axis gain: one value, or one per axis); repeatable")
      ->allow_extra_args(false);
  app.add_option("--controller-config", r.controller_config,
                 "read the controller's parameters from a YAML file of KEY: VALUE (--controller-set wins over it)")
      ->each(notEmpty("--controller-config"));
  app.add_option("--duration", r.duration_s,
                 "simulated time of one trial [s] (default " + (info ? seconds(info->duration_s) : "the scenario's") + ")")
      ->each(notEmpty("--duration"));
  app.add_option("--dt", r.dt_s, "integration step [s] (default " + (info ? seconds(info->dt_s) : "the scenario's") + ")")
      ->each(notEmpty("--dt"));
}

ResolvedRun resolveRunRequest(const RunRequest& r, const scenarios::Scenario& probe) {
  if (!r.empty_option.empty()) {
    throw scenarios::ParamError(r.empty_option + " was given an empty string (leave the option out for its default)");
  }
  const scenarios::ScenarioInfo info = probe.info();
  ResolvedRun run(scenarios::makeParamSet(probe));
  run.duration_s = timeOption("--duration", r.duration_s, info.duration_s);
  run.dt_s = timeOption("--dt", r.dt_s, info.dt_s);
  checkDurationAndStep(run.duration_s, run.dt_s);
  scenarios::ControllerSelection& c = run.controller;
  if (!r.config.empty()) {
    const scenarios::ConfigFile file = scenarios::readConfigFile(r.config);
    file.applyTo(run.params);
    c.name = file.controller;
    c.config = file.controller_params;
    c.config_path = file.path;
  }
  for (const auto& s : r.sets) run.params.setAssignment(s);
  if (!r.controller.empty()) c.name = r.controller;  // the command line wins over the file
  if (!r.controller_config.empty()) {
    c.controller_config = scenarios::readControllerConfigFile(r.controller_config);
    c.controller_config_path = r.controller_config;
  }
  c.sets = r.controller_sets;
  return run;
}

}  // namespace robosim::app
