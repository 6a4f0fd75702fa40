// Comparison helpers shared by the model tests.
#pragma once

#include <algorithm>

#include <Eigen/Dense>

namespace robosim::test {

// ||a - b|| / max(1, ||b||): relative for large references, absolute near zero.
inline double relErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

}  // namespace robosim::test
