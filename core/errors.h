// Errors raised for bad input at the boundary (models, parameters, configurations). Scenario
// binaries map every one of them to exit code 2.
#pragma once

#include <stdexcept>

namespace robosim::core {

// Bad user input about a model: missing file, malformed XML, unknown body, bad value.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A controller that cannot work with the model or parameters it is given: sizes that do not
// match (the message says expected and got), an unknown frame or joint, a command on a
// passive dof.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace robosim::core
