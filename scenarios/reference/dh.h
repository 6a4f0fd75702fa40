// Classical Denavit-Hartenberg transforms, written from the convention itself:
//   i-1 A_i = Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha).
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace robosim::reference {

struct DhRow {
  double alpha, a, d, theta;  // [rad], [m], [m], [rad]
};

Eigen::Matrix4d dhTransform(const DhRow& row);

// Product of the rows' transforms: 0 T_n.
Eigen::Matrix4d dhChain(const std::vector<DhRow>& rows);

}  // namespace robosim::reference
