#include "controllers/registry.h"

#include <cmath>

#include "controllers/computed_torque.h"
#include "controllers/elastic_energy_shaping.h"
#include "controllers/energy_shaping.h"
#include "controllers/joint_velocity_tracking.h"
#include "controllers/kinematic_task_frame.h"
#include "controllers/min_norm_velocity.h"
#include "controllers/null_space_gradient.h"
#include "controllers/pd_iterative_feedforward.h"
#include "controllers/pid.h"
#include "controllers/plugin_loader.h"
#include "controllers/polar2r_payload_regressor.h"
#include "controllers/slotine_li.h"
#include "controllers/task_frame_fl.h"
#include "controllers/task_priority_energy.h"
#include "core/errors.h"
#include "core/joint_references.h"
#include "core/min_time_trajectory.h"
#include "core/task_frame.h"
#include "core/trajectory.h"

namespace robosim::controllers {

namespace {

using core::ParamSet;
using core::ParamSpec;
using core::Task;
using Eigen::VectorXd;

// A per-axis parameter: one value for every axis, or one per axis.
VectorXd perAxis(const ParamSet& p, const std::string& key, long n, const std::string& who) {
  const std::vector<double>& v = p.numbers(key);
  if (v.size() == 1) return VectorXd::Constant(n, v[0]);
  if (static_cast<long>(v.size()) == n) return Eigen::Map<const VectorXd>(v.data(), n);
  throw core::ConfigError(who + ": parameter '" + key + "' has " + std::to_string(v.size()) + " values, the task " +
                          std::to_string(n) + " axes: give one value for all of them, or " + std::to_string(n));
}

const core::PointTask& needPoint(const Task& t, const std::string& who) {
  if (!t.point) throw core::ConfigError(who + " needs a point reference (task space); this exercise's task states none");
  return *t.point;
}

void needJointReference(const Task& t, const std::string& who) {
  if (!t.joint_reference) throw core::ConfigError(who + " needs a joint reference; this exercise's task states none");
}

ParamSpec minSingularValue() {
  return ParamSpec::number("min_singular_value", 1e-6, "m/rad", "below this smallest singular value of the task Jacobian: a singularity (exit 3)")
      .positive();
}

// A fixed task frame R (identity when the task states none); a rotating one is refused.
Eigen::MatrixXd fixedTaskFrame(const core::PointTask& t, const std::string& who) {
  const long m = static_cast<long>(t.axes.size());
  if (!t.task_frame) return Eigen::MatrixXd::Identity(m, m);
  if (!dynamic_cast<const core::ConstantTaskFrame*>(t.task_frame.get())) {
    throw core::ConfigError(who + " needs a fixed task frame; this exercise's task frame rotates along the path");
  }
  Eigen::MatrixXd R(m, m), Omega(m, m);
  t.task_frame->evaluate(0, R, Omega);
  return R;
}

// The rigid mass-pulley regulated to theta = 0.5 m: the joint-space example of three controllers.
ControllerExample massPulleyExample() {
  ControllerExample e;
  e.task.joints = {"theta"};
  e.task.joint_reference = std::make_shared<core::ConstantReference>(VectorXd::Constant(1, 0.5));
  e.model = "models/mass_pulley_rigid.xml";
  e.actuated = {"theta"};
  e.q0 = {0.1, 0.1};
  return e;
}

// --- the exercise's law of each scenario ---------------------------------------------------------

ControllerFactory taskFrameFL() {
  ControllerFactory f{"task_frame_fl", "task-frame feedback linearization with decoupled task-frame PD (seed 000 ex. 2)"};
  f.params = {ParamSpec::vector("kp", {25}, "1/s^2", "proportional gain along each task-frame axis").anySize(),
              ParamSpec::vector("kd", {10}, "1/s", "derivative gain along each task-frame axis").anySize(),
              minSingularValue()};
  f.needs = "a point reference with a fixed task frame";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    const core::PointTask& pt = needPoint(t, "task_frame_fl");
    TaskFrameFLParams c;
    c.frame = pt.frame;
    c.task_axes = pt.axes;
    c.R = fixedTaskFrame(pt, "task_frame_fl");
    c.kp = perAxis(p, "kp", static_cast<long>(pt.axes.size()), "task_frame_fl");
    c.kd = perAxis(p, "kd", static_cast<long>(pt.axes.size()), "task_frame_fl");
    c.reference = pt.reference;
    c.axis_names = pt.axis_names;
    c.min_singular_value = p.number("min_singular_value");
    return std::make_unique<TaskFrameFL>(c);
  };
  f.example = [] {
    ControllerExample e;
    core::PointTask pt;
    pt.axes = {0, 1};
    Eigen::Matrix2d R;
    R << 0.6, -0.8, 0.8, 0.6;
    pt.task_frame = std::make_shared<core::ConstantTaskFrame>(R);
    const Eigen::Vector2d Pi(2, 1), Pf(1, 2.5);
    pt.reference = std::make_shared<core::LinearPath>(Pi, Pf, std::make_shared<core::Quintic>((Pf - Pi).norm(), 1.0));
    pt.axis_names = {"t", "n"};
    e.task.point = pt;
    e.set = {"kp=4,16", "kd=4,8"};
    e.model = "models/rp_planar.xml";
    e.q0 = {0.3, 2.0};
    return e;
  };
  return f;
}

ControllerFactory pid() {
  ControllerFactory f{"pid", "joint PID with the integral as integrated controller state (seed 000 ex. 3)"};
  f.params = {ParamSpec::vector("kp", {60}, "N/m | N m/rad", "proportional gain per joint").anySize(),
              ParamSpec::vector("kd", {20}, "N s/m | N m s/rad", "derivative gain per joint").anySize(),
              ParamSpec::vector("ki", {30}, "N/(m s) | N m/(rad s)", "integral gain per joint").anySize()};
  f.needs = "a joint reference";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    needJointReference(t, "pid");
    const long n = static_cast<long>(t.joints.size());
    PidParams c;
    c.joints = t.joints;
    c.kp = perAxis(p, "kp", n, "pid");
    c.kd = perAxis(p, "kd", n, "pid");
    c.ki = perAxis(p, "ki", n, "pid");
    c.reference = t.joint_reference;
    return std::make_unique<Pid>(c);
  };
  f.example = massPulleyExample;
  return f;
}

ControllerFactory pdIterativeFeedforward() {
  ControllerFactory f{"pd_iterative_feedforward", "PD with a feedforward learned over trials (seed 000 ex. 3, ILC)"};
  f.params = {ParamSpec::vector("kp", {50}, "N/m | N m/rad", "proportional gain per joint").anySize(),
              ParamSpec::vector("kd", {20}, "N s/m | N m s/rad", "derivative gain per joint").anySize(),
              ParamSpec::vector("learning_ratio", {1}, "", "learning gain KL of the update as a multiple of kp (1: KL = KP, the seed's)")
                  .anySize(),
              ParamSpec::vector("v0", {0}, "N | N m", "feedforward of the first trial per joint").anySize()};
  f.needs = "a joint reference";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    const std::string who = "pd_iterative_feedforward";
    needJointReference(t, who);
    const long n = static_cast<long>(t.joints.size());
    PdIterativeFeedforwardParams c;
    c.joints = t.joints;
    c.kp = perAxis(p, "kp", n, who);
    c.kd = perAxis(p, "kd", n, who);
    c.learning_gain = perAxis(p, "learning_ratio", n, who).cwiseProduct(c.kp);  // KL = ratio KP
    c.v0 = perAxis(p, "v0", n, who);
    c.reference = t.joint_reference;
    return std::make_unique<PdIterativeFeedforward>(c);
  };
  f.example = massPulleyExample;
  return f;
}

ControllerFactory slotineLi() {
  ControllerFactory f{"slotine_li", "Slotine-Li adaptive tracking with a regressor of the unknown part (seed 003 ex. 3)"};
  f.params = {ParamSpec::vector("kp", {100}, "N m/rad | N/m", "diagonal of KP per joint").anySize(),
              ParamSpec::vector("kd", {20}, "N m s/rad | N s/m", "diagonal of KD per joint, > 0").anySize(),
              ParamSpec::vector("gamma", {1}, "", "diagonal of the adaptation gain Gamma, per coefficient").anySize().positive(),
              ParamSpec::vector("rho0", {0}, "", "initial estimate of the coefficients").anySize()};
  f.needs = "a joint reference of every dof and a regressor of the plant's unknown part";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    needJointReference(t, "slotine_li");
    if (!t.regressor) throw core::ConfigError("slotine_li needs a regressor of the plant's unknown part; this exercise's task states none");
    const long n = t.joint_reference->dim(), r = static_cast<long>(t.regressor->coefficients().size());
    SlotineLiParams c;
    c.kp = perAxis(p, "kp", n, "slotine_li");
    c.kd = perAxis(p, "kd", n, "slotine_li");
    c.gamma = perAxis(p, "gamma", r, "slotine_li").asDiagonal();
    c.rho0 = perAxis(p, "rho0", r, "slotine_li");
    c.reference = t.joint_reference;
    c.regressor = t.regressor;
    return std::make_unique<SlotineLi>(c);
  };
  f.example = [] {
    ControllerExample e;
    e.task.joint_reference = std::make_shared<core::SinusoidReference>(
        Eigen::Vector2d(0, 0.2), std::vector<core::SinusoidReference::Term>{{0, 1.0, 1.0, 0}, {1, 0.6, 1.7, 0.3}});
    e.task.joints = {"q1", "q2"};
    e.task.regressor = std::make_shared<Polar2rPayloadRegressor>(0.6, 9.81);
    e.set = {"gamma=0.05,0.5,0.5,2"};
    e.model = "models/polar2r_payload.xml";
    e.controller_model = "models/polar2r.xml";
    e.q0 = {0.3, 0.2};
    return e;
  };
  return f;
}

ControllerFactory kinematicTaskFrame() {
  ControllerFactory f{"kinematic_task_frame",
                      "joint velocities J# (p_d' + (R K R^T - Omega) e) in a fixed or rotating task frame (002 ex. 3, 004 ex. 3)"};
  f.params = {ParamSpec::vector("k", {10}, "1/s", "gain along each task-frame axis").anySize(), minSingularValue()};
  f.needs = "a point reference";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    const core::PointTask& pt = needPoint(t, "kinematic_task_frame");
    const long m = static_cast<long>(pt.axes.size());
    KinematicTaskFrameParams c;
    c.frame = pt.frame;
    c.task_axes = pt.axes;
    c.k = perAxis(p, "k", m, "kinematic_task_frame");
    c.reference = pt.reference;
    c.task_frame = pt.task_frame ? pt.task_frame : std::make_shared<core::ConstantTaskFrame>(Eigen::MatrixXd::Identity(m, m));
    c.axis_names = pt.axis_names;
    c.min_singular_value = p.number("min_singular_value");
    return std::make_unique<KinematicTaskFrame>(c);
  };
  f.example = [] {
    ControllerExample e;
    core::PointTask pt;
    pt.axes = {0, 1};
    auto circle = std::make_shared<core::CirclePath>(Eigen::Vector2d(0.9, 0.6), 0.3, 1.0, true);
    pt.reference = circle;
    pt.task_frame = std::make_shared<core::PlanarTangentFrame>(circle);
    pt.axis_names = {"rx", "ry"};
    e.task.command = core::CommandKind::kJointVelocity;
    e.task.point = pt;
    e.set = {"k=10,20"};
    e.model = "models/planar2r.xml";
    e.q0 = {0.2, 1.6};
    return e;
  };
  return f;
}

ControllerFactory nullSpaceGradient() {
  ControllerFactory f{"null_space_gradient",
                      "joint velocities -alpha (I - J# J) grad H: joint-range optimisation in the null space (000 ex. 1)"};
  f.params = {ParamSpec::number("alpha", 1, "1/s", "gradient step").positive(),
              ParamSpec::number("k_task", 0, "1/s", "task-error correction (0: the seed's law)").nonNegative(),
              minSingularValue()};
  f.needs = "a point reference and a joint range";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    const core::PointTask& pt = needPoint(t, "null_space_gradient");
    if (t.q_min.size() == 0) throw core::ConfigError("null_space_gradient needs a joint range; this exercise's task states none");
    NullSpaceGradientParams c;
    c.frame = pt.frame;
    c.task_axes = pt.axes;
    c.reference = pt.reference;
    c.q_min = t.q_min;
    c.q_max = t.q_max;
    c.alpha = p.number("alpha");
    c.k_task = p.number("k_task");
    c.min_singular_value = p.number("min_singular_value");
    return std::make_unique<NullSpaceGradient>(c);
  };
  f.example = [] {
    ControllerExample e;
    core::PointTask pt;
    pt.axes = {0, 1};
    pt.reference = std::make_shared<core::ConstantReference>(Eigen::Vector2d::Zero());
    e.task.command = core::CommandKind::kJointVelocity;
    e.task.point = pt;
    e.task.q_min = Eigen::Vector3d::Constant(-3 * M_PI / 4);
    e.task.q_max = Eigen::Vector3d::Constant(3 * M_PI / 4);
    e.set = {"alpha=100"};
    e.model = "models/planar3r.xml";
    e.q0 = {1.0, 2 * M_PI / 3, 2 * M_PI / 3};
    return e;
  };
  return f;
}

ControllerFactory minNormVelocity() {
  ControllerFactory f{"min_norm_velocity",
                      "joint velocities J# v + (I - J# J) z: minimum-norm task velocity plus null-space motion (004 ex. 2)"};
  f.params = {minSingularValue()};
  f.needs = "a point reference (its velocity is the task velocity)";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    const core::PointTask& pt = needPoint(t, "min_norm_velocity");
    MinNormVelocityParams c;
    c.frame = pt.frame;
    c.task_axes = pt.axes;
    c.task_velocity = pt.reference;
    c.null_velocity = t.null_velocity;
    c.min_singular_value = p.number("min_singular_value");
    return std::make_unique<MinNormVelocity>(c);
  };
  f.example = [] {
    ControllerExample e;
    core::PointTask pt;
    pt.frame = "frame4";
    pt.axes = {0, 1, 2};
    pt.reference = std::make_shared<core::BlendedVelocityReference>(Eigen::Vector3d(1, 0, 1), Eigen::Vector3d::Zero(), 0.1, 0.1);
    e.task.command = core::CommandKind::kJointVelocity;
    e.task.point = pt;
    e.task.null_velocity =
        std::make_shared<core::BlendedVelocityReference>(Eigen::Vector4d::Zero(), Eigen::Vector4d(0, 0, 0, 1), 0.1, 0.1);
    e.model = "models/spatial4r.xml";
    e.q0 = {0.1, -0.2, -0.3, 0.1};
    return e;
  };
  return f;
}

ControllerFactory jointVelocityTracking() {
  ControllerFactory f{"joint_velocity_tracking", "joint velocities q_d' + K (q_d - q) along a planned joint trajectory (002 ex. 1, 2)"};
  f.params = {ParamSpec::vector("k", {5}, "1/s", "gain per joint").anySize().nonNegative()};
  f.needs = "a joint reference";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    needJointReference(t, "joint_velocity_tracking");
    JointVelocityTrackingParams c;
    c.joints = t.joints;
    c.k = perAxis(p, "k", static_cast<long>(t.joints.size()), "joint_velocity_tracking");
    c.reference = t.joint_reference;
    return std::make_unique<JointVelocityTracking>(c);
  };
  f.example = [] {
    ControllerExample e;
    e.task.command = core::CommandKind::kJointVelocity;
    e.task.joints = {"q1", "q2"};
    e.task.joint_reference = std::make_shared<core::MinTimeJointTrajectory>(
        Eigen::Vector2d(0.6435, 5), Eigen::Vector2d(2.3562, 1.4142), Eigen::Vector2d(2, 2.5), Eigen::Vector2d(3, 1.5));
    e.model = "models/rp_planar.xml";
    e.q0 = {0.6435, 5.0};
    return e;
  };
  return f;
}

ControllerFactory energyShaping() {
  ControllerFactory f{"energy_shaping", "tau = g - (alpha/2) M q': the kinetic energy decays as exp(-alpha t) (003 ex. 2a)"};
  f.params = {ParamSpec::number("alpha", 1, "1/s", "decay rate of the kinetic energy").positive()};
  f.make = [](const Task&, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    return std::make_unique<EnergyShaping>(EnergyShapingParams{p.number("alpha")});
  };
  f.example = [] {
    ControllerExample e;
    e.set = {"alpha=2"};
    e.model = "models/planar3r_vertical.xml";
    e.q0 = {0.3, -0.5, 0.8};
    return e;
  };
  return f;
}

ControllerFactory taskPriorityEnergy() {
  ControllerFactory f{"task_priority_energy",
                      "primary task acceleration realized exactly, torque closest to energy shaping in the I, M^-2 or M^-1 norm (003 ex. 2b)"};
  f.params = {ParamSpec::vector("kp", {100}, "1/s^2", "task proportional gain per axis").anySize().nonNegative(),
              ParamSpec::vector("kd", {20}, "1/s", "task derivative gain per axis").anySize().nonNegative(),
              ParamSpec::number("alpha", 1, "1/s", "energy-shaping rate of the secondary torque").positive(),
              ParamSpec::choice("norm", "23", {"23", "26", "28"},
                                "torque norm: 23 = M^-2 (eq. 23), 26 = identity (eq. 26), 28 = M^-1 (eq. 28)"),
              minSingularValue()};
  f.needs = "a point reference";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    const core::PointTask& pt = needPoint(t, "task_priority_energy");
    const long m = static_cast<long>(pt.axes.size());
    TaskPriorityEnergyParams c;
    c.frame = pt.frame;
    c.task_axes = pt.axes;
    c.reference = pt.reference;
    c.kp = perAxis(p, "kp", m, "task_priority_energy");
    c.kd = perAxis(p, "kd", m, "task_priority_energy");
    c.alpha = p.number("alpha");
    const std::string& n = p.text("norm");
    c.norm = n == "26" ? TorqueNorm::kIdentity : n == "28" ? TorqueNorm::kInverseInertia : TorqueNorm::kInertiaSquared;
    c.min_singular_value = p.number("min_singular_value");
    return std::make_unique<TaskPriorityEnergy>(c);
  };
  f.example = [] {
    ControllerExample e;
    core::PointTask pt;
    pt.axes = {0, 2};
    pt.reference = std::make_shared<core::CirclePath>(Eigen::Vector2d(2.5, 0.66), 0.25, 0.5, false);
    e.task.point = pt;
    e.set = {"alpha=2", "norm=26"};
    e.model = "models/planar3r_vertical.xml";
    e.q0 = {0.3, -0.5, 0.8};
    return e;
  };
  return f;
}

ControllerFactory elasticEnergyShaping() {
  ControllerFactory f{"elastic_energy_shaping",
                      "motor torques giving the total kinetic energy of an elastic-joint robot Tdot = -beta T, DLS near zero motor speed (003 ex. 2c)"};
  f.params = {ParamSpec::number("beta", 1, "1/s", "decay rate of the total kinetic energy").positive(),
              ParamSpec::number("mu", 1, "rad/s", "damping of the least-squares factor at theta' = 0").positive(),
              ParamSpec::number("dls_speed", 1, "rad/s", "the damped factor is used while |theta'| < dls_speed").nonNegative()};
  f.make = [](const Task&, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    return std::make_unique<ElasticEnergyShaping>(
        ElasticEnergyShapingParams{p.number("beta"), p.number("mu"), p.number("dls_speed")});
  };
  f.example = [] {
    ControllerExample e;
    e.set = {"beta=3"};
    e.model = "models/elastic_joint_2r.xml";
    e.actuated = {"theta1", "theta2"};
    e.q0 = {0.3, -0.5, 0.4, -0.4};
    return e;
  };
  return f;
}

// --- controllers no exercise prescribes ----------------------------------------------------------

ControllerFactory computedTorque() {
  ControllerFactory f{"computed_torque",
                      "inverse dynamics: e'' + kd e' + kp e = 0 for a joint or task-space point reference, joint equalities kept"};
  f.params = {ParamSpec::vector("kp", {25}, "1/s^2", "proportional gain per reference coordinate").anySize(),
              ParamSpec::vector("kd", {10}, "1/s", "derivative gain per reference coordinate").anySize(),
              ParamSpec::choice("space", "auto", {"auto", "joint", "task"},
                                "which reference of the task: auto = the point if the task has one, else the joints")};
  f.needs = "a joint reference or a point reference";
  f.make = [](const Task& t, const ParamSet& p) -> std::unique_ptr<core::Controller> {
    const std::string& space = p.text("space");
    const bool task_space = space == "task" || (space == "auto" && t.point);
    ComputedTorqueParams c;
    long m = 0;
    if (task_space) {
      c.point = needPoint(t, "computed_torque");
      m = static_cast<long>(c.point->axes.size());
    } else {
      needJointReference(t, "computed_torque");
      c.joints = t.joints;
      c.joint_reference = t.joint_reference;
      m = static_cast<long>(t.joints.size());
    }
    c.kp = perAxis(p, "kp", m, "computed_torque");
    c.kd = perAxis(p, "kd", m, "computed_torque");
    return std::make_unique<ComputedTorque>(c);
  };
  f.example = massPulleyExample;
  return f;
}

}  // namespace

const std::vector<ControllerFactory>& controllerRegistry() {
  static const std::vector<ControllerFactory> entries = {
      taskFrameFL(),        pid(),           pdIterativeFeedforward(), slotineLi(),
      kinematicTaskFrame(), nullSpaceGradient(), minNormVelocity(),    jointVelocityTracking(),
      energyShaping(),      taskPriorityEnergy(), elasticEnergyShaping(), computedTorque(),
  };
  return entries;
}

const ControllerFactory& findController(const std::string& name) {
  if (isPluginPath(name)) return loadControllerPlugin(name).factory;
  std::string names;
  for (const auto& e : controllerRegistry()) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw core::ConfigError("unknown controller '" + name + "' (registered: " + names +
                          "; or a plug-in's file: --controller ./libmine.so)");
}

core::ParamSet controllerParams(const ControllerFactory& factory) { return core::ParamSet(factory.params); }

std::unique_ptr<core::Controller> makeController(const std::string& name, const core::Task& task, const core::ParamSet& params) {
  return findController(name).make(task, params);
}

std::unique_ptr<core::Controller> makeController(const std::string& name, const core::Task& task,
                                                 const std::vector<std::string>& set) {
  const ControllerFactory& f = findController(name);
  core::ParamSet p = controllerParams(f);
  for (const std::string& s : set) p.setAssignment(s, "--controller-set");
  return f.make(task, p);
}

}  // namespace robosim::controllers
