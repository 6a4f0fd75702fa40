// Kinematics of the spatial 4R of seed 004 ex. 1-2 (DH: alpha = (-pi/2, 0, -pi/2, 0),
// a = (0, a2, a3, 0), d = (d1, 0, 0, d4)), written out by hand from the DH product:
//   p4 = ( c1 r, s1 r, d1 - a2 s2 - a3 s23 - d4 c23 ),  r = a2 c2 + a3 c23 - d4 s23
//   J_L = dp4/dq (eq. 2), J_A = (z0 z1 z2 z3) = ((0,0,1), (-s1,c1,0), (-s1,c1,0), (-c1 s23, -s1 s23, -c23))
//   det of J_L's first 3 columns = a2 (a3 s3 + d4 c3) r
#pragma once

#include <Eigen/Dense>

namespace robosim::reference::spatial4r {

struct Lengths {
  double d1 = 0.333, a2 = 0.45, a3 = 0.1, d4 = 0.5;  // [m]
};

Eigen::Vector3d position(const Lengths& l, const Eigen::Vector4d& q);         // O4 in frame 0
Eigen::Matrix<double, 3, 4> linearJacobian(const Lengths& l, const Eigen::Vector4d& q);
Eigen::Matrix<double, 3, 4> angularJacobian(const Eigen::Vector4d& q);
Eigen::Matrix3d rotation(const Eigen::Vector4d& q);                            // 0R4 (columns x4 y4 z4)
double linearJacobianDet(const Lengths& l, const Eigen::Vector4d& q);          // eq. (5)
// The two roots of a3 sin q3 + d4 cos q3 = 0 in (-pi, pi]: q3 = atan2(-d4, a3) and that + pi.
Eigen::Vector2d singularElbowAngles(const Lengths& l);
// At q = 0 (eq. 9): J_L(0)^# v = (0, (a3 v_x/d4 - v_z)/a2, (v_z - (a2 + a3) v_x/d4)/a2, 0) + the
// y part: J_L(0) column 1 = (0, a2 + a3, 0), so q̇1 = v_y / (a2 + a3).
Eigen::Vector4d minimumNormAtZero(const Lengths& l, const Eigen::Vector3d& v);

}  // namespace robosim::reference::spatial4r
