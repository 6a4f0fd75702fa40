// How commanded joint torques reach the plant, and which dofs can be actuated at all.
// A dof with a plain motor (joint transmission, fixed gain, no bias or activation dynamics) is
// driven through it, so the motor's ctrlrange saturates as on the real robot; an actuated dof
// without one receives the torque as a generalized force (qfrc_applied, as for URDF models).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

namespace robosim::sim {

class Actuation {
 public:
  // actuated_joints: the joints the scenario drives; empty means the dofs with a motor, or every
  // dof if the model has no motors. Throws ModelError for an unknown joint.
  Actuation(const mjModel* m, const std::vector<std::string>& actuated_joints);

  const std::vector<bool>& actuated() const { return actuated_; }  // (nv)
  bool allActuated() const;
  // Writes tau (nv; 0 on passive dofs) into d's ctrl (motors) and qfrc_applied (the rest).
  void applyTorque(mjData* d, const Eigen::VectorXd& tau) const;
  // Generalized forces only (the velocity servo computes its own full torque).
  void applyGeneralizedForce(mjData* d, const Eigen::VectorXd& tau) const;

 private:
  const mjModel* m_;
  std::vector<bool> actuated_;
  std::vector<int> dof_actuator_;        // (nv) motor of each dof, -1 for none
  std::vector<double> torque_per_ctrl_;  // (nv) gain * gear of that motor
};

}  // namespace robosim::sim
