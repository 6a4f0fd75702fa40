// Validation of gain vectors shared by the joint-space controllers.
#pragma once

#include <string>

#include <Eigen/Dense>

#include "core/errors.h"

namespace robosim::controllers {

// Throws core::ConfigError "<who>: |<name>| = <size>, expected <n>" or for non-finite entries.
inline void requireGain(const std::string& who, const std::string& name, const Eigen::VectorXd& v, Eigen::Index n) {
  if (v.size() != n) {
    throw core::ConfigError(who + ": |" + name + "| = " + std::to_string(v.size()) + ", expected " + std::to_string(n));
  }
  if (!v.allFinite()) throw core::ConfigError(who + ": " + name + " must be finite");
}

}  // namespace robosim::controllers
