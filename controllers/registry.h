// Every controller, by name: the one list scenarios, the conformance test and the benchmark use.
// Controllers are built from their own typed parameter structs (validated in their constructors).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Dense>

#include "controllers/elastic_energy_shaping.h"
#include "controllers/energy_shaping.h"
#include "controllers/joint_velocity_tracking.h"
#include "controllers/kinematic_task_frame.h"
#include "controllers/min_norm_velocity.h"
#include "controllers/null_space_gradient.h"
#include "controllers/pd_iterative_feedforward.h"
#include "controllers/pid.h"
#include "controllers/slotine_li.h"
#include "controllers/task_frame_fl.h"
#include "controllers/task_priority_energy.h"
#include "core/controller.h"

namespace robosim::controllers {

using ControllerParams = std::variant<TaskFrameFLParams, PidParams, PdIterativeFeedforwardParams, SlotineLiParams,
                                      KinematicTaskFrameParams, NullSpaceGradientParams, MinNormVelocityParams,
                                      JointVelocityTrackingParams, EnergyShapingParams,
                                      TaskPriorityEnergyParams, ElasticEnergyShapingParams>;

struct ControllerEntry {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<core::Controller>(const ControllerParams&)> make;
  // An example for the conformance test and the benchmark, on the model of the controller's own
  // scenario: a valid configuration, the plant (and controller model, if different), the joints
  // the plant actuates (empty: all) and a start state away from singularities.
  std::string scenario;
  std::function<ControllerParams()> example;
  std::string example_model;
  std::string example_controller_model;  // empty: the plant's own
  std::vector<std::string> example_actuated;
  std::vector<double> example_q0;
};

const std::vector<ControllerEntry>& controllerRegistry();

// Throws core::ConfigError listing the registered names if `name` is unknown, or naming the
// parameter type the controller takes if `params` holds another.
std::unique_ptr<core::Controller> makeController(const std::string& name, const ControllerParams& params);

}  // namespace robosim::controllers
