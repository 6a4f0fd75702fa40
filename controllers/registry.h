// Every controller, by name. Scenarios and tests pick controllers here.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "sim/trajectory.h"

namespace robosim::controllers {

// Generic construction data: numeric parameters by key, plus a reference trajectory.
struct ControllerConfig {
  std::map<std::string, std::vector<double>> values;
  std::shared_ptr<const sim::TaskReference> reference;
};

struct ControllerEntry {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Controller>(const ControllerConfig&)> make;
  // A configuration valid for `example_model` (used by the conformance test).
  std::function<ControllerConfig()> example;
  std::string example_model;  // model file
  std::string example_point;  // its task point
};

const std::vector<ControllerEntry>& controllerRegistry();

// Throws std::invalid_argument listing the registered names if `name` is unknown.
std::unique_ptr<Controller> makeController(const std::string& name, const ControllerConfig& config);

}  // namespace robosim::controllers
