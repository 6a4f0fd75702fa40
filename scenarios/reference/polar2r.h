// Closed-form dynamics of the polar 2R robot of seed 003 ex. 3 (models/polar2r*.xml),
// derived by hand from its DH table (alpha1 = pi/2, d1; a2) and Lagrangian.
//   O2 = (a2 c2 c1, a2 c2 s1, d1 + a2 s2);  link-2 angular velocity in frame 2:
//   w = (s2 q1', c2 q1', q2').
//   Link 2 (mass m2, com at a2/2 on x2, inertia diag(I2x, I2y, I2z) in frame-2 axes) and a
//   payload (m_p at O2, diag(Ipx, Ipy, Ipz)) give T = 1/2 (A + B c2^2) q1'^2 + 1/2 M22 q2'^2:
//     A = I1z + I2x + Ipx,  B = m2 (a2/2)^2 + I2y - I2x + m_p a2^2 + Ipy - Ipx,
//     M22 = m2 (a2/2)^2 + I2z + m_p a2^2 + Ipz;
//   c = (-2 B s2 c2 q1' q2', B s2 c2 q1'^2);  g = (0, (m2 a2/2 + m_p a2) g0 c2).
#pragma once

#include <Eigen/Dense>

#include "scenarios/reference/dh.h"

namespace robosim::reference::polar2r {

struct Params {
  double d1 = 0.5, a2 = 0.6;                             // [m]
  double I1z = 0.0025;                                   // link 1 about z0 [kg m^2]
  double m2 = 1.5, I2x = 0.000675, I2y = 0.0453375, I2z = 0.0453375;
  double mp = 0, Ipx = 0, Ipy = 0, Ipz = 0;              // payload
  double g0 = 9.81;
};

std::vector<DhRow> dhTable(const Params& p, const Eigen::Vector2d& q);
Eigen::Matrix2d inertia(const Params& p, const Eigen::Vector2d& q);
Eigen::Vector2d coriolis(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd);
Eigen::Vector2d gravity(const Params& p, const Eigen::Vector2d& q);
Eigen::Matrix<double, 3, 2> tipJacobian(const Params& p, const Eigen::Vector2d& q);  // of O2
// Christoffel factorization c = C(q, q') q' of the closed form: C = B s2 c2 [[-q2', -q1'], [q1', 0]].
Eigen::Matrix2d coriolisMatrix(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd);

// The payload's contribution to the dynamics is linear in the minimal coefficients (read off the
// kinetic energy above: the payload adds Ipx to A, Ipy - Ipx + m_p a2^2 to B, Ipz + m_p a2^2 to M22,
// and m_p a2 g0 c2 to g2):
//   rho = (Ipx, Ipy + m_p a2^2 - Ipx, Ipz + m_p a2^2, m_p) = T pi,  pi = (Ipx, Ipy, Ipz, m_p).
Eigen::Vector4d payloadCoefficients(const Params& p);
// pi = T^{-1} rho: the payload parameters that a coefficient vector stands for.
Eigen::Vector4d payloadParameters(const Eigen::Vector4d& rho, double a2);

}  // namespace robosim::reference::polar2r
