// The controller's view of a model at one state, computed by MuJoCo: inertia, gravity,
// Coriolis and passive forces separately, any number of frames (pose, 6 x nv Jacobian,
// J̇q̇), Christoffel products C(q, q̇) v, the actuated-dof mask and the dof names.
// Computed for the *controller model*: the plant's own, or a nominal or deliberately wrong one.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "core/mujoco_handles.h"

namespace robosim::core {

// A site or body frame of the model, in world coordinates.
struct Frame {
  std::string name;
  Eigen::Vector3d p;  // origin [m]
  Eigen::Matrix3d R;  // orientation: columns are the frame's axes
  // (6 x nv): rows 0-2 map q̇ to the origin's linear velocity [m/s], rows 3-5 to the angular velocity [rad/s].
  Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor> J;
  // (6) J̇ q̇: the origin's linear acceleration [m/s^2] and the angular acceleration [rad/s^2] at q̈ = 0.
  Eigen::Matrix<double, 6, 1> Jdot_qd;
};

class ModelTerms {
 public:
  // m: the model the terms come from (not owned; must outlive this). frames: names of sites
  // or bodies (a site wins over a body of the same name). Throws ConfigError naming an
  // unknown frame and listing the model's sites and bodies. Every dof is actuated until
  // setActuated() says otherwise.
  ModelTerms(const mjModel* m, const std::vector<std::string>& frames);

  // Every term at q (nq), qd (nv), on this object's own data: the kinematics, inertia, velocity
  // and bias stages of MuJoCo (the full position and velocity stages for models with tendons).
  // Allocates nothing.
  void evaluate(const double* q, const double* qd);
  // Reads the terms from d, data of the same model on which the position and velocity stages
  // have run (mj_fwdPosition, mj_fwdVelocity). Cheaper than evaluate(); coriolisTimes() is
  // unavailable until the next evaluate(). Allocates nothing.
  void extract(const mjData* d);

  const mjModel* model() const { return m_; }
  int nq() const { return m_->nq; }
  int nv() const { return m_->nv; }
  const Eigen::MatrixXd& M() const { return M_; }          // (nv x nv) inertia M(q)
  const Eigen::VectorXd& gravity() const { return g_; }    // (nv) g(q)
  const Eigen::VectorXd& coriolis() const { return c_; }   // (nv) c(q, q̇) = C(q, q̇) q̇
  const Eigen::VectorXd& bias() const { return bias_; }    // (nv) c + g (MuJoCo's qfrc_bias)
  // (nv) passive generalized forces acting on the robot (joint and tendon springs, dampers;
  // MuJoCo's qfrc_passive), so that M q̈ + c + g = τ + passive.
  const Eigen::VectorXd& passive() const { return passive_; }
  int frameCount() const { return static_cast<int>(frames_.size()); }
  const Frame& frame(int i) const { return frames_[i].frame; }

  // out (nv) = C(q, q̇) v for the Christoffel factorization of c (so that Ṁ - 2C is skew-symmetric):
  // the symmetric bilinear form B(q̇, v) with B(q̇, q̇) = c, by one pass of MuJoCo's recursive
  // Newton-Euler terms over the tree with the velocities of q̇ and of v (trees of hinge and slide
  // joints); for ball and free joints by polarization of MuJoCo's bias forces,
  // (c(q, q̇ + v) - c(q, q̇ - v)) / 4. Needs evaluate() (own data). Allocates nothing.
  void coriolisTimes(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;

  // Which dofs the plant can actuate (nv); commands on the others must be 0.
  void setActuated(std::vector<bool> actuated);
  const std::vector<bool>& actuated() const { return actuated_; }
  // The first dof of a joint; throws ConfigError listing the model's joints.
  int dofOfJoint(const std::string& joint) const;
  // The joint name of a dof ("<joint>_<k>" for the k-th dof of a multi-dof joint).
  std::string dofName(int dof) const;
  // "m" for a translational dof, "rad" for a rotational one.
  const char* dofUnit(int dof) const;

 private:
  struct FrameSlot {
    Frame frame;
    int site = -1, body = -1;
    std::vector<int> chain_dofs;  // dofs moving the frame's body (its ancestors' dofs)
  };
  void readFrom(const mjData* d);
  void computeGravity(const mjData* d);
  void computeFrame(const mjData* d, FrameSlot& f);

  const mjModel* m_;
  DataPtr own_;  // scratch of evaluate() and coriolisTimes()
  bool own_valid_ = false;
  std::vector<FrameSlot> frames_;
  std::vector<bool> actuated_;
  Eigen::MatrixXd M_;
  Eigen::VectorXd g_, c_, bias_, passive_, qd_;
  bool hinges_and_slides_ = true;  // every joint: coriolisTimes() takes the one-pass route
  mutable Eigen::VectorXd plus_, minus_;  // coriolisTimes scratch (nv)
  mutable std::vector<double> vel_v_, acc_, frc_;  // (nbody x 6) coriolisTimes scratch
};

}  // namespace robosim::core
