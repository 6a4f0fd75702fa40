// A controller plug-in: a shared library of one's own, built against an installed robosim
// (find_package(robosim 0.3), linking robosim::core), that any exercise runs with
//
//   robosim NAME --controller ./libmine.so [--controller-set KEY=VALUE ...] [--controller-config FILE]
//
// The library exports two C symbols, which ROBOSIM_CONTROLLER_PLUGIN below writes:
//   robosim_controller_plugin_abi  an int, kControllerPluginAbi of the headers it was built with;
//                                  robosim refuses a library of another version (exit 2)
//   robosim_controller_plugin      fills a ControllerPlugin: the plug-in's name, version string,
//                                  parameters (ParamSpecs, shown by --list-params) and its factory,
//                                  make(task, params), which builds the controller for the
//                                  exercise's task (core/task.h) — the same as a registered one.
//
// The controller implements core/controller.h. Bad input from it is exit 2: throw core::ConfigError
// (or anything) from make/configure/reset when the task or the model does not fit. During the run a
// throw, a non-finite command or state derivative, or ControllerOutput::failure stops the run as a
// simulation failure (exit 3, with what was computed written). compute() should not allocate: what it
// allocates is counted and reported in summary.json ("plugin" → "compute_allocations").
//
//   std::unique_ptr<robosim::core::Controller> makeMine(const robosim::core::Task& task,
//                                                       const robosim::core::ParamSet& p) { ... }
//   robosim::core::ControllerPlugin describe() {
//     return {"my_pid", "1.0", "a PID with anti-windup",
//             {robosim::core::ParamSpec::number("kp", 80, "N/m", "proportional gain").positive()}, makeMine,
//             "pid"};
//   }
//   ROBOSIM_CONTROLLER_PLUGIN(describe)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/params.h"
#include "core/task.h"

namespace robosim::core {

// Raised whenever a type that crosses the plug-in boundary changes (the controller contract, Task,
// ParamSpec, Observation, ModelTerms, ControllerPlugin): a plug-in is rebuilt against the new headers.
constexpr int kControllerPluginAbi = 2;  // 2: Controller::memory(), Observation::memory

struct ControllerPlugin {
  std::string name;         // the controller's name in summary.json, the report and messages
  std::string version;      // the plug-in's own version string, recorded in summary.json
  std::string description;  // one line
  std::vector<ParamSpec> params;  // its parameters: defaults, units, meanings, ranges
  // Builds the controller for the exercise's task with `params` (a ParamSet of `params` after the
  // user's --controller-config and --controller-set).
  std::function<std::unique_ptr<Controller>(const Task& task, const ParamSet& params)> make;
  // The registered law it re-implements ("task_frame_fl", "pid", "slotine_li", ...; `robosim NAME
  // --list-params` names each exercise's), or empty. On an exercise whose own law that is, the plug-in
  // is graded as that law: it receives the exercise's values of that law's parameters (its prescribed
  // gains: declare the same keys), every check of the exercise's law applies, and it must publish the
  // signals those checks and pictures read (the same names and units as robosim's law). Elsewhere, and
  // when empty, it is graded as another law: by what the plant did, the own law's checks not applicable.
  std::string implements;
};

}  // namespace robosim::core

// The two symbols of a plug-in; `describe` is a function returning its ControllerPlugin.
#define ROBOSIM_CONTROLLER_PLUGIN(describe)                                                                    \
  extern "C" __attribute__((visibility("default"))) const int robosim_controller_plugin_abi =               \
      ::robosim::core::kControllerPluginAbi;                                                                 \
  extern "C" __attribute__((visibility("default"))) void robosim_controller_plugin(                         \
      ::robosim::core::ControllerPlugin* out) {                                                              \
    *out = describe();                                                                                       \
  }
