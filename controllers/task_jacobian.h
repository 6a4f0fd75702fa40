// The rows of a frame's Jacobian that form a task, and the minimum-norm (pseudo-)inverse that
// kinematic controllers use: J# = J^T (J J^T)^{-1} for a full-row-rank (m x n) J, m <= n, and the
// projector P = I - J# J onto its null space. Fixed maximum sizes: nothing allocates per tick.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/controller.h"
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

// The common part of the kinematic task controllers: joint-velocity commands from one frame's
// task rows, the robot checked in configure() (m <= n <= kMaxDofs, every dof actuated) and the
// minimum-norm inverse of its Jacobian.
class KinematicTaskController : public core::Controller {
 public:
  core::CommandKind commandKind() const final { return core::CommandKind::kJointVelocity; }
  core::ObservationRequest request() const final { return {{frame_}, {}, false}; }
  // Throws core::ConfigError (prefixed by the controller's name) for a robot that does not fit.
  void configure(const core::ModelTerms& model) override;

 protected:
  // Validates the task axes (max_axis: 2 for position tasks, 5 with angular velocity).
  KinematicTaskController(std::string who, std::string frame, std::vector<int> task_axes, int max_axis,
                          double min_singular_value);
  // The task rows of the frame's Jacobian factored; false where J is singular.
  bool factor(const core::Observation& obs) { return inv_.compute(obs.model->frame(0), axes_, n_, min_sv_); }

  std::string who_, frame_;
  std::vector<int> axes_;
  int m_ = 0, n_ = 0;
  double min_sv_;
  MinNormInverse inv_;
};

}  // namespace robosim::controllers
