// Task frames of kinematic tracking: the orientation R(t) of the frame in which the error is
// decoupled, and its angular velocity Omega(t) = Rdot R^T (skew, in world coordinates), so that
// the rotated error e_R = R^T e obeys ė_R = R^T (ė - Omega e).
#pragma once

#include <memory>

#include <Eigen/Dense>

#include "core/reference.h"

namespace robosim::core {

class TaskFrame {
 public:
  virtual ~TaskFrame() = default;
  virtual int dim() const = 0;
  // Writes R (dim x dim, columns = task axes) and Omega (dim x dim) at t_s. Returns false where
  // the frame is undefined (a path tangent at zero speed). Allocates nothing.
  virtual bool evaluate(double t_s, Eigen::Ref<Eigen::MatrixXd> R, Eigen::Ref<Eigen::MatrixXd> Omega) const = 0;
};

// A fixed frame (a linear path): Omega = 0.
class ConstantTaskFrame final : public TaskFrame {
 public:
  // Throws TrajectoryError unless R is square and orthonormal.
  explicit ConstantTaskFrame(Eigen::MatrixXd R);
  int dim() const override { return static_cast<int>(R_.rows()); }
  bool evaluate(double t_s, Eigen::Ref<Eigen::MatrixXd> R, Eigen::Ref<Eigen::MatrixXd> Omega) const override;

 private:
  Eigen::MatrixXd R_;
};

// The frame moving with a planar reference point: x_r along the desired velocity (the path's
// tangent in the direction of motion), y_r = x_r turned by +90 degrees; its rate is the
// curvature times the speed, omega = (ẋ ÿ - ẏ ẍ) / |ṗ|^2. Undefined where the reference is at rest.
class PlanarTangentFrame final : public TaskFrame {
 public:
  // Throws TrajectoryError unless the reference is planar (dim 2).
  explicit PlanarTangentFrame(std::shared_ptr<const Reference> path, double min_speed = 1e-9);
  int dim() const override { return 2; }
  bool evaluate(double t_s, Eigen::Ref<Eigen::MatrixXd> R, Eigen::Ref<Eigen::MatrixXd> Omega) const override;

 private:
  std::shared_ptr<const Reference> path_;
  double min_speed_;
};

}  // namespace robosim::core
