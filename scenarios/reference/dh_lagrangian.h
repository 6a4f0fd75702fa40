// The Lagrangian dynamics of an open chain of revolute joints described by a classical
// DH table, written from the textbook formulas and independent of MuJoCo:
//   M(q) = sum_i m_i Jv_i^T Jv_i + Jw_i^T R_i I_i R_i^T Jw_i      (geometric Jacobians of
//          each link's centre of mass, link i attached to DH frame i),
//   c_k  = sum_ij Gamma_kij q'_i q'_j,  Gamma_kij = 1/2 (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k),
//   g    = dU/dq,  U = -sum_i m_i g0^T p_ci,
// with the derivatives of M and U exact by forward-mode automatic differentiation.
// A reference for model tests of the DH robots (polar 2R, spatial 4R, planar chains).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "scenarios/reference/dh.h"

namespace robosim::reference {

struct DhLink {
  DhRow row;                // theta is the joint offset: theta_i = row.theta + q_i
  double mass = 0;          // [kg]
  Eigen::Vector3d com_i;    // centre of mass in DH frame i [m]
  Eigen::Matrix3d inertia_i = Eigen::Matrix3d::Zero();  // barycentric, frame-i axes [kg m^2]
};

struct DhDynamics {
  Eigen::MatrixXd M;  // (n x n)
  Eigen::VectorXd c;  // (n) Coriolis/centrifugal
  Eigen::VectorXd g;  // (n) gravity
};

// gravity_0: gravity acceleration in frame 0, e.g. (0, 0, -9.81).
DhDynamics dhDynamics(const std::vector<DhLink>& links, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::Vector3d& gravity_0);

// 0 T_i for i = 1..n at q (frame n last).
std::vector<Eigen::Matrix4d> dhFrames(const std::vector<DhLink>& links, const Eigen::VectorXd& q);

// Geometric (linear) Jacobian (3 x n) of a point p_W carried by the last link:
// column j = z_{j-1} x (p - o_{j-1}), frames expressed in W = T_W0 * frame 0.
Eigen::Matrix<double, 3, Eigen::Dynamic> dhPointJacobian(const std::vector<DhLink>& links, const Eigen::VectorXd& q,
                                                         const Eigen::Vector3d& p_W,
                                                         const Eigen::Matrix4d& T_W0 = Eigen::Matrix4d::Identity());

}  // namespace robosim::reference
