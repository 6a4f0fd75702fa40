#include "controllers/registry.h"

#include <cmath>

#include "controllers/polar2r_payload_regressor.h"
#include "core/errors.h"
#include "core/joint_references.h"
#include "core/min_time_trajectory.h"
#include "core/task_frame.h"
#include "core/trajectory.h"

namespace robosim::controllers {

namespace {

template <class C, class P>
std::function<std::unique_ptr<core::Controller>(const ControllerParams&)> builder(const char* name, const char* type) {
  return [name, type](const ControllerParams& v) -> std::unique_ptr<core::Controller> {
    const P* p = std::get_if<P>(&v);
    if (!p) throw core::ConfigError(std::string("controller '") + name + "' is built from " + type);
    return std::make_unique<C>(*p);
  };
}

ControllerParams exampleTaskFrameFL() {
  TaskFrameFLParams p;
  p.frame = "ee";
  p.task_axes = {0, 1};
  p.R.resize(2, 2);
  p.R << 0.6, -0.8, 0.8, 0.6;
  p.kp = Eigen::Vector2d(4, 16);
  p.kd = Eigen::Vector2d(4, 8);
  const Eigen::Vector2d Pi(2, 1), Pf(1, 2.5);
  p.reference = std::make_shared<core::LinearPath>(Pi, Pf, std::make_shared<core::Quintic>((Pf - Pi).norm(), 1.0));
  p.axis_names = {"t", "n"};
  return p;
}

ControllerParams examplePid() {
  PidParams p;
  p.joints = {"theta"};
  p.kp = Eigen::VectorXd::Constant(1, 60);
  p.kd = Eigen::VectorXd::Constant(1, 20);
  p.ki = Eigen::VectorXd::Constant(1, 30);
  p.reference = std::make_shared<core::ConstantReference>(Eigen::VectorXd::Constant(1, 0.5));
  return p;
}

ControllerParams examplePdIterativeFeedforward() {
  PdIterativeFeedforwardParams p;
  p.joints = {"theta"};
  p.kp = Eigen::VectorXd::Constant(1, 50);
  p.kd = Eigen::VectorXd::Constant(1, 20);
  p.reference = std::make_shared<core::ConstantReference>(Eigen::VectorXd::Constant(1, 0.5));
  return p;
}

ControllerParams exampleSlotineLi() {
  SlotineLiParams p;
  p.kp = Eigen::Vector2d(100, 100);
  p.kd = Eigen::Vector2d(20, 20);
  p.gamma = Eigen::Vector4d(0.05, 0.5, 0.5, 2).asDiagonal();
  p.reference = std::make_shared<core::SinusoidReference>(
      Eigen::Vector2d(0, 0.2), std::vector<core::SinusoidReference::Term>{{0, 1.0, 1.0, 0}, {1, 0.6, 1.7, 0.3}});
  p.regressor = std::make_shared<Polar2rPayloadRegressor>(0.6, 9.81);
  return p;
}

ControllerParams exampleKinematicTaskFrame() {
  KinematicTaskFrameParams p;
  p.task_axes = {0, 1};
  p.k = Eigen::Vector2d(10, 20);
  auto circle = std::make_shared<core::CirclePath>(Eigen::Vector2d(0.9, 0.6), 0.3, 1.0, true);
  p.reference = circle;
  p.task_frame = std::make_shared<core::PlanarTangentFrame>(circle);
  p.axis_names = {"rx", "ry"};
  return p;
}

ControllerParams exampleNullSpaceGradient() {
  NullSpaceGradientParams p;
  p.task_axes = {0, 1};
  p.reference = std::make_shared<core::ConstantReference>(Eigen::Vector2d::Zero());
  p.q_min = Eigen::Vector3d::Constant(-3 * M_PI / 4);
  p.q_max = Eigen::Vector3d::Constant(3 * M_PI / 4);
  p.alpha = 100;
  return p;
}

ControllerParams exampleMinNormVelocity() {
  MinNormVelocityParams p;
  p.frame = "frame4";
  p.task_axes = {0, 1, 2};
  p.task_velocity = std::make_shared<core::BlendedVelocityReference>(Eigen::Vector3d(1, 0, 1), Eigen::Vector3d::Zero(), 0.1, 0.1);
  p.null_velocity = std::make_shared<core::BlendedVelocityReference>(Eigen::Vector4d::Zero(), Eigen::Vector4d(0, 0, 0, 1), 0.1, 0.1);
  return p;
}

ControllerParams exampleJointVelocityTracking() {
  JointVelocityTrackingParams p;
  p.joints = {"q1", "q2"};
  p.k = Eigen::Vector2d(5, 5);
  p.reference = std::make_shared<core::MinTimeJointTrajectory>(Eigen::Vector2d(0.6435, 5), Eigen::Vector2d(2.3562, 1.4142),
                                                                Eigen::Vector2d(2, 2.5), Eigen::Vector2d(3, 1.5));
  return p;
}

ControllerParams exampleEnergyShaping() { return EnergyShapingParams{2.0}; }

ControllerParams exampleTaskPriorityEnergy() {
  TaskPriorityEnergyParams p;
  p.task_axes = {0, 2};
  p.reference = std::make_shared<core::CirclePath>(Eigen::Vector2d(2.5, 0.66), 0.25, 0.5, false);
  p.kp = Eigen::Vector2d(100, 100);
  p.kd = Eigen::Vector2d(20, 20);
  p.alpha = 2;
  p.norm = TorqueNorm::kIdentity;
  return p;
}

ControllerParams exampleElasticEnergyShaping() { return ElasticEnergyShapingParams{3.0, 1.0, 1.0}; }

}  // namespace

const std::vector<ControllerEntry>& controllerRegistry() {
  static const std::vector<ControllerEntry> entries = {
      {"task_frame_fl", "task-frame feedback linearization with decoupled task-frame PD (seed 000 ex. 2)",
       builder<TaskFrameFL, TaskFrameFLParams>("task_frame_fl", "TaskFrameFLParams"), "rp_task_frame_fl",
       exampleTaskFrameFL, "models/rp_planar.xml", "", {}, {0.3, 2.0}},
      {"pid", "joint PID with the integral as integrated controller state (seed 000 ex. 3)",
       builder<Pid, PidParams>("pid", "PidParams"), "mass_pulley_pid", examplePid, "models/mass_pulley_rigid.xml", "",
       {"theta"}, {0.1, 0.1}},
      {"pd_iterative_feedforward", "PD with a feedforward learned over trials (seed 000 ex. 3, ILC)",
       builder<PdIterativeFeedforward, PdIterativeFeedforwardParams>("pd_iterative_feedforward",
                                                                     "PdIterativeFeedforwardParams"),
       "mass_pulley_ilc", examplePdIterativeFeedforward, "models/mass_pulley_rigid.xml", "", {"theta"}, {0.1, 0.1}},
      {"slotine_li", "Slotine-Li adaptive tracking with a regressor of the unknown part (seed 003 ex. 3)",
       builder<SlotineLi, SlotineLiParams>("slotine_li", "SlotineLiParams"), "polar2r_adaptive", exampleSlotineLi,
       "models/polar2r_payload.xml", "models/polar2r.xml", {}, {0.3, 0.2}},
      {"kinematic_task_frame", "joint velocities J# (p_d' + (R K R^T - Omega) e) in a fixed or rotating task frame (002 ex. 3, 004 ex. 3)",
       builder<KinematicTaskFrame, KinematicTaskFrameParams>("kinematic_task_frame", "KinematicTaskFrameParams"),
       "planar2r_circle", exampleKinematicTaskFrame, "models/planar2r.xml", "", {}, {0.2, 1.6}},
      {"null_space_gradient", "joint velocities -alpha (I - J# J) grad H: joint-range optimisation in the null space (000 ex. 1)",
       builder<NullSpaceGradient, NullSpaceGradientParams>("null_space_gradient", "NullSpaceGradientParams"),
       "planar3r_joint_range", exampleNullSpaceGradient, "models/planar3r.xml", "", {}, {1.0, 2 * M_PI / 3, 2 * M_PI / 3}},
      {"min_norm_velocity", "joint velocities J# v + (I - J# J) z: minimum-norm task velocity plus null-space motion (004 ex. 2)",
       builder<MinNormVelocity, MinNormVelocityParams>("min_norm_velocity", "MinNormVelocityParams"),
       "spatial4r_kinematics", exampleMinNormVelocity, "models/spatial4r.xml", "", {}, {0.1, -0.2, -0.3, 0.1}},
      {"joint_velocity_tracking", "joint velocities q_d' + K (q_d - q) along a planned joint trajectory (002 ex. 1, 2)",
       builder<JointVelocityTracking, JointVelocityTrackingParams>("joint_velocity_tracking", "JointVelocityTrackingParams"),
       "rp_min_time", exampleJointVelocityTracking, "models/rp_planar.xml", "", {}, {0.6435, 5.0}},
      {"energy_shaping", "tau = g - (alpha/2) M q': the kinetic energy decays as exp(-alpha t) (003 ex. 2a)",
       builder<EnergyShaping, EnergyShapingParams>("energy_shaping", "EnergyShapingParams"), "energy_decay",
       exampleEnergyShaping, "models/planar3r_vertical.xml", "", {}, {0.3, -0.5, 0.8}},
      {"task_priority_energy",
       "primary task acceleration realized exactly, torque closest to energy shaping in the I, M^-2 or M^-1 norm (003 ex. 2b)",
       builder<TaskPriorityEnergy, TaskPriorityEnergyParams>("task_priority_energy", "TaskPriorityEnergyParams"),
       "task_priority_energy", exampleTaskPriorityEnergy, "models/planar3r_vertical.xml", "", {}, {0.3, -0.5, 0.8}},
      {"elastic_energy_shaping",
       "motor torques giving the total kinetic energy of an elastic-joint robot Tdot = -beta T, DLS near zero motor speed (003 ex. 2c)",
       builder<ElasticEnergyShaping, ElasticEnergyShapingParams>("elastic_energy_shaping", "ElasticEnergyShapingParams"),
       "elastic_joint_energy", exampleElasticEnergyShaping, "models/elastic_joint_2r.xml", "", {"theta1", "theta2"},
       {0.3, -0.5, 0.4, -0.4}},
  };
  return entries;
}

std::unique_ptr<core::Controller> makeController(const std::string& name, const ControllerParams& params) {
  std::string names;
  for (const auto& e : controllerRegistry()) {
    if (e.name == name) return e.make(params);
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw core::ConfigError("unknown controller '" + name + "' (registered: " + names + ")");
}

}  // namespace robosim::controllers
