// A --config YAML file: KEY: VALUE pairs for the exercise's parameters (lists for vectors), and an
// optional `controller:` section — a name (`controller: computed_torque`) or a mapping with an
// optional `name:` and the controller's own KEY: VALUE pairs (what --controller and
// --controller-set give on the command line; the command line wins).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "scenarios/params.h"

namespace robosim::scenarios {

struct ConfigFile {
  std::string path;
  std::vector<std::pair<std::string, std::string>> params;  // key, value as text (vectors comma-joined)
  std::string controller;  // the controller section's name; empty: none given
  std::vector<std::pair<std::string, std::string>> controller_params;

  // Sets every exercise parameter of the file in `params` (origin: the file's path). Throws ParamError.
  void applyTo(ParamSet& params) const;
  void applyControllerParamsTo(ParamSet& params) const;
};

// Reads and checks the file's shape (one mapping, no duplicate keys, scalars or lists of scalars).
// Throws ParamError naming the file and what is wrong.
ConfigFile readConfigFile(const std::string& path);
// A --controller-config file: one mapping of the controller's own KEY: VALUE pairs (no sections).
// Throws ParamError naming the file and what is wrong.
std::vector<std::pair<std::string, std::string>> readControllerConfigFile(const std::string& path);

}  // namespace robosim::scenarios
