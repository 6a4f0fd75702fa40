// What an exercise asks of a controller — its task — apart from any controller that performs it
// (DESIGN.md, "the seam"): the references to track (joint space, task space or both), the frame
// and task frame they are stated in, the command kind the plant takes, the joints it actuates, and
// the exercise's structural data a law may need (a joint range to stay within, the plant's part
// that is unknown). A controller factory (controllers/registry.h) builds any registered controller
// from a Task and that controller's own parameters; the exercise's own law is built the same way.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/command.h"
#include "core/reference.h"
#include "core/regressor.h"
#include "core/task_frame.h"

namespace robosim::core {

// A point of the robot to move along a reference, in world coordinates.
struct PointTask {
  std::string frame = "ee";  // site or body of the controller model whose origin is the task point
  // World coordinates forming the task: 0-2 the origin's x, y, z; 3-5 the frame's angular velocity
  // (velocity tasks only): {0, 1} = (x, y).
  std::vector<int> axes;
  // p_d(t), dim axes.size(): position, velocity, acceleration (a velocity task reads the velocity).
  std::shared_ptr<const Reference> reference;
  // R(t) whose columns are the axes the exercise states its errors along; null: the world axes.
  std::shared_ptr<const TaskFrame> task_frame;
  std::vector<std::string> axis_names;  // names of the task-frame axes in signal names; empty: 1, 2, ...
};

struct Task {
  // What the plant is commanded with: joint torques/forces, or joint velocities (kinematic control).
  CommandKind command = CommandKind::kTorque;
  // The one-dof joints the exercise regulates in joint space, in order, and q_d(t) of them
  // (dim joints.size()); both empty/null when the exercise states no joint reference.
  std::vector<std::string> joints;
  std::shared_ptr<const Reference> joint_reference;
  // A point to track in task space, if the exercise states one.
  std::optional<PointTask> point;
  // A joint motion to add in the task's null space (dim nv): its velocity output is z(t).
  std::shared_ptr<const Reference> null_velocity;
  // The joint range [rad | m] (dim nv each) an exercise keeps the robot inside; empty: none.
  Eigen::VectorXd q_min, q_max;
  // The part of the plant's dynamics the controller does not know, linear in coefficients (an
  // adaptive exercise); null: the controller model is the whole truth.
  std::shared_ptr<const Regressor> regressor;
};

}  // namespace robosim::core
