// What a controller sends to the plant.
#pragma once

#include <Eigen/Dense>

namespace robosim::core {

enum class CommandKind { kTorque, kJointVelocity };

struct Command {
  CommandKind kind = CommandKind::kTorque;
  // (nv) joint torque/force [N m | N] or joint velocity [rad/s | m/s]. Entries of passive
  // (unactuated) dofs must stay 0: the simulation refuses anything else as a configuration error.
  Eigen::VectorXd value;
};

}  // namespace robosim::core
