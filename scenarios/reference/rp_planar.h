// Closed-form model of the RP planar robot of seed 000 ex. 2, derived by hand from its
// Lagrangian (independent of MuJoCo): the reference for checks and model tests.
//   p = q2 (cos q1, sin q1)
//   T = 1/2 (I1 + I2 + m2 (q2 - dc2)^2) q1'^2 + 1/2 m2 q2'^2
//   M = diag(I1 + I2 + m2 (q2 - dc2)^2, m2)
//   c = (2 m2 (q2 - dc2) q1' q2', -m2 (q2 - dc2) q1'^2),   g = 0 (horizontal plane)
#pragma once

#include <Eigen/Dense>

namespace robosim::reference::rp_planar {

struct Params {
  double m2, dc2, I1, I2;  // [kg], [m], [kg m^2], [kg m^2]
};

Eigen::Vector2d position(const Eigen::Vector2d& q);
Eigen::Matrix2d jacobian(const Eigen::Vector2d& q);
Eigen::Vector2d jacobianDotQd(const Eigen::Vector2d& q, const Eigen::Vector2d& qd);
Eigen::Matrix2d inertia(const Params& p, const Eigen::Vector2d& q);
Eigen::Vector2d coriolis(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd);

// Task frame of a linear path: R = (t n), t = (Pf - Pi)/|Pf - Pi|, n = t rotated by +90 deg.
Eigen::Matrix2d pathFrame(const Eigen::Vector2d& Pi, const Eigen::Vector2d& Pf);

// Bang-coast-bang timing: A = V^2 / (T V - L), Ts = V / A.
double bangCoastBangAcceleration(double L, double V, double T);

// u of eq. (8): M J^{-1} (R (R^T p̈_d + K_D R^T ė + K_P R^T e) - J̇ q̇) + c.
Eigen::Vector2d taskFrameFLCommand(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                   const Eigen::Matrix2d& R, const Eigen::Vector2d& kp, const Eigen::Vector2d& kd,
                                   const Eigen::Vector2d& pd, const Eigen::Vector2d& vd, const Eigen::Vector2d& ad);

}  // namespace robosim::reference::rp_planar
