// Loading MJCF and URDF models with errors a user can act on.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "core/errors.h"
#include "core/mujoco_handles.h"

namespace robosim::sim {

// Bad user input about a model (exit code 2 in scenario binaries).
using core::ModelError;
using core::ModelPtr;
using core::DataPtr;

// Returns `path` if it exists relative to the working directory, else the same path
// under the source tree (so binaries work from any directory). Throws ModelError
// naming both places when neither exists.
std::string resolveModelPath(const std::string& path);
// `relative` among robosim's own files (the installed share/robosim, or the source tree of a build
// tree): its path there, or "" when it is not one of them.
std::string robosimOwnFile(const std::string& relative);

// Loads an MJCF (.xml) or URDF (.urdf) file. Throws ModelError with MuJoCo's
// message (which carries the XML line) prefixed by the file name. A model in which no two geoms
// can collide gets contacts disabled (mjDSBL_CONTACT): the same results, without the collision
// pipeline's cost at every step. A file loaded before in this process, its text unchanged since,
// is a copy of the model compiled then (files it includes are not compared).
ModelPtr loadModel(const std::string& path);

// Loads a model from XML text (tests embed small models this way).
ModelPtr loadModelFromString(const std::string& xml, const std::string& name = "model.xml");

// Installs MuJoCo error/warning handlers once per process: errors become
// std::runtime_error instead of exit(), warnings go to stderr.
void installMujocoHandlers();

}  // namespace robosim::sim
