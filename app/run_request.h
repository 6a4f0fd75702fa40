// What every door asks of one run, in one form: the scenario binary's command line, the settings a
// sweep's runs share, and robosim.run's arguments (which it hands over as that command line). The
// options are declared once (addRunRequestOptions, used by the binary and the sweep) and resolved
// once (resolveRunRequest) into what a scenarios::Runner is built from.
#pragma once

#include <string>
#include <vector>

#include "scenarios/runner.h"

namespace CLI {
class App;
}  // namespace CLI

namespace robosim::app {

struct RunRequest {
  std::string config;                        // --config FILE: the exercise's parameters (and a controller section)
  std::vector<std::string> sets;             // --set KEY=VALUE, in order; they win over --config
  std::string controller;                    // --controller NAME|FILE; "": the exercise's own law
  std::vector<std::string> controller_sets;  // --controller-set KEY=VALUE
  std::string controller_config;             // --controller-config FILE
  std::string duration_s, dt_s;              // --duration, --dt as given; "": the scenario's default
  // The first of these options given an empty string ("--config ''", a script's unset variable):
  // refused by resolveRunRequest rather than taken as absent.
  std::string empty_option;
};

// The options above on `app`, with the scenario's defaults in their help (info null: "the scenario's").
// `scope` ends each help text ("" for one run, " of every run" for a sweep).
void addRunRequestOptions(CLI::App& app, RunRequest& request, const scenarios::ScenarioInfo* info,
                          const std::string& scope = "");

struct ResolvedRun {
  explicit ResolvedRun(scenarios::ParamSet p) : params(std::move(p)) {}
  scenarios::ParamSet params;              // the scenario's, after --config then --set
  scenarios::ControllerSelection controller;
  double duration_s = 0, dt_s = 0;         // validated: finite, > 0, the trial a whole number of steps
};

// The request applied to the scenario's parameters (makeParamSet(probe)). Throws ParamError or
// core::ConfigError naming the option or key (bad input, exit 2).
ResolvedRun resolveRunRequest(const RunRequest& request, const scenarios::Scenario& probe);

}  // namespace robosim::app
