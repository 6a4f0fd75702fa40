// A compiled model whose numbers are all finite. MuJoCo 2.2 takes pos="nan 0 0", mass="nan" or
// size="1e999" with at most a warning ("XML contains a 'NaN'"), and a run on such a model would be
// simulated and graded; robosim refuses it (exit 2), naming the element.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace robosim::sim {

// Throws core::ModelError "model 'PATH': <element> has a non-finite <field>[<k>] (nan): ..." for the
// first real number of `m` (its arrays, its <option>) that is NaN or infinite.
void requireFiniteModel(const mjModel* m, const std::string& path);

}  // namespace robosim::sim
