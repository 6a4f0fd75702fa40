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

// Magnitude g0 [m/s^2] of gravity, keeping its direction. Throws ModelError if the model has
// no gravity to scale or g0 is negative.
void setGravityMagnitude(mjModel* m, double g0);

// Planar chains (models/planar*.xml, elastic_joint_2r.xml): gives link `i` (1-based, body
// "link<i>") the length L [m] and mass m [kg] of a uniform thin rod (mL^2/12 about its centre):
// moves the next joint (body "link<i+1>") or the tip site "ee", the centre of mass and
// the inertia, and stretches the drawn capsule (whose radius adds no inertia). Throws ModelError if the model lacks them.
void setPlanarLinkLength(mjModel* m, int i, double length_m, double mass_kg);
// Places a body (or, if there is none of that name, a site) at value * direction (+ offset) in its
// parent body's frame, the next
// link of a chain: the parent's capsule or cylinder geom of the same name as the parent body,
// if it runs from the parent's origin along direction, is stretched to reach it. Inertias stay.
// Throws ModelError for an unknown name or a value <= 0.
void setLinkOffset(mjModel* m, const std::string& name, const Eigen::Vector3d& direction, double value_m,
                   const Eigen::Vector3d& offset);
// Joint range [-half_range, half_range] [rad | m], the joint limited. Throws ModelError for an
// unknown joint or half_range <= 0.
void setSymmetricJointRange(mjModel* m, const std::string& joint, double half_range);

// Recomputes the model constants derived from masses (mj_setConst). Call once after
// edits: constraint regularization (e.g. a rigid cable's equality) scales with them.
void finalizeParams(mjModel* m);

}  // namespace robosim::sim
