// The joints a joint-space controller acts on: names resolved to dofs of the controller model,
// each a one-dof joint the plant actuates.
#pragma once

#include <string>
#include <vector>

#include "core/model_terms.h"

namespace robosim::controllers {

struct JointSet {
  std::vector<std::string> names;
  std::vector<int> dofs;           // velocity (dof) index of each, in names' order
  std::vector<int> qpos;           // position (qpos) index of each
  std::vector<std::string> units;  // "m" or "rad"

  // Throws core::ConfigError (prefixed by `who`) for an unknown, multi-dof or passive joint.
  static JointSet resolve(const core::ModelTerms& model, const std::vector<std::string>& joints, const std::string& who);
};

}  // namespace robosim::controllers
