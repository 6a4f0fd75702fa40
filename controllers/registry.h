// Every controller, by name: the one list that the scenarios, the command line (--controller),
// the conformance test and the benchmark use. An entry is a factory: the controller's own
// parameters as ParamSpecs (key, default, unit, meaning, range) and make(task, params), which
// builds it for an exercise's task (core/task.h). An exercise's own law is built through the same
// factory as any other controller a user picks for it.
//
// To add a controller: its header and .cc in controllers/, one entry in registry.cc's list, the
// .cc in controllers/CMakeLists.txt (docs/dev/adding-a-controller.md).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/params.h"
#include "core/task.h"

namespace robosim::controllers {

// A task and parameters the controller works with, on the model of its own scenario: for the
// conformance test and the benchmark.
struct ControllerExample {
  core::Task task;
  std::vector<std::string> set;           // KEY=VALUE assignments of the controller's parameters
  std::string model;                      // the plant
  std::string controller_model;           // empty: the plant's own
  std::vector<std::string> actuated;      // joints the plant actuates (empty: all)
  std::vector<double> q0;                 // a start state away from singularities
};

struct ControllerFactory {
  std::string name;
  std::string description;  // one line
  std::vector<core::ParamSpec> params;  // its own parameters
  // What it reads from a task ("a joint reference", "a point reference"): a task without it is a
  // ConfigError that says so. Empty: it needs nothing from the task.
  std::string needs;
  // Builds the controller for `task` with `params` (a ParamSet of `params` above). Throws
  // core::ConfigError (the task lacks what it needs, sizes that do not fit) or core::ParamError.
  std::function<std::unique_ptr<core::Controller>(const core::Task& task, const core::ParamSet& params)> make;
  std::function<ControllerExample()> example;
};

const std::vector<ControllerFactory>& controllerRegistry();
// The registered controller `name`, or the plug-in's factory when `name` is a file (a '/' in it, or
// ending in ".so": controllers/plugin_loader.h). Throws core::ConfigError listing the registered
// names if `name` is unknown, or saying what is wrong with the plug-in.
const ControllerFactory& findController(const std::string& name);
// The factory's parameters at their defaults.
core::ParamSet controllerParams(const ControllerFactory& factory);
// findController(name).make(task, params).
std::unique_ptr<core::Controller> makeController(const std::string& name, const core::Task& task,
                                                 const core::ParamSet& params);
// The same with the parameters' defaults and then `set` (KEY=VALUE each, as --controller-set).
std::unique_ptr<core::Controller> makeController(const std::string& name, const core::Task& task,
                                                 const std::vector<std::string>& set = {});

}  // namespace robosim::controllers
