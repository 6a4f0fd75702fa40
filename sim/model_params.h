// Physical parameters written into a loaded mjModel, so that scenario parameters
// (masses, centres of mass, inertias) change the plant itself.
#pragma once

#include <string>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

namespace robosim::sim {

// Id of the named body; throws ModelError listing the model's bodies if absent.
int bodyId(const mjModel* m, const std::string& body);

// Mass [kg] of a body.
void setBodyMass(mjModel* m, const std::string& body, double mass_kg);

// Centre of mass [m] in the body frame.
void setBodyCom(mjModel* m, const std::string& body, const Eigen::Vector3d& com_B);

// Principal inertia [kg m^2] about the centre of mass, principal axes = body axes.
// Throws ModelError if the values violate the triangle inequality or are not positive.
void setBodyInertia(mjModel* m, const std::string& body, const Eigen::Vector3d& inertia_diag);

// Stiffness [N/m or N m/rad] of a tendon's spring (e.g. an elastic cable).
void setTendonStiffness(mjModel* m, const std::string& tendon, double stiffness);

// Recomputes the model constants derived from masses (mj_setConst). Call once after
// edits: constraint regularization (e.g. a rigid cable's equality) scales with them.
void finalizeParams(mjModel* m);

}  // namespace robosim::sim
