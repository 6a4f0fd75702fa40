// The rows of a frame's Jacobian that form a task, and the minimum-norm (pseudo-)inverse that
// kinematic controllers use: J# = J^T (J J^T)^{-1} for a full-row-rank (m x n) J, m <= n, and the
// projector P = I - J# J onto its null space. Fixed maximum sizes: nothing allocates per tick.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/model_terms.h"

namespace robosim::controllers {

constexpr int kMaxTaskDim = 6;
constexpr int kMaxDofs = 12;
using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxDofs>;     // (m x n)
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTaskDim, 1>;                         // (m)
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDofs, 1>;                             // (n)
using DofMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDofs, kMaxDofs>;         // (n x n)

// Task axes: 0-2 the frame origin's x, y, z (world), 3-5 the frame's angular velocity about x, y, z.
// Throws core::ConfigError (prefixed by who) for an empty, repeated or out-of-range axis list;
// max_axis = 2 for position tasks.
void validateTaskAxes(const std::vector<int>& axes, int max_axis, const std::string& who);
// "x", "y", "z", "wx", "wy", "wz"
const char* taskAxisName(int axis);

// Smallest eigenvalue of a symmetric positive semi-definite matrix of size 1..3, in closed form
// (a general eigensolver costs more than the rest of a kinematic controller's compute()).
double smallestEigenvalue(const Eigen::Matrix<double, 1, 1>& A);
double smallestEigenvalue(const Eigen::Matrix2d& A);
double smallestEigenvalue(const Eigen::Matrix3d& A);

class MinNormInverse {
 public:
  // The task rows of frame F's Jacobian, then J J^T factored. Returns false (and leaves the
  // inverse unusable) when the smallest singular value of J is below min_singular_value.
  bool compute(const core::Frame& F, const std::vector<int>& axes, int nv, double min_singular_value);
  const TaskMatrix& J() const { return J_; }
  double smallestSingularValue() const { return sigma_min_; }
  // out (n) = J# v
  void solve(const TaskVector& v, DofVector& out) const;
  // out (n) = (I - J# J) z
  void project(const DofVector& z, DofVector& out) const;

 private:
  template <int M>
  void factorFixed();

  TaskMatrix J_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxTaskDim> JJt_, JJt_inv_;  // m <= 3: the inverse
  Eigen::LDLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxTaskDim>> ldlt_;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxTaskDim, kMaxTaskDim>> eig_;
  double sigma_min_ = 0;
};

}  // namespace robosim::controllers
