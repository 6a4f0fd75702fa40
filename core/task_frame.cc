#include "core/task_frame.h"

#include "core/trajectory.h"

namespace robosim::core {

ConstantTaskFrame::ConstantTaskFrame(Eigen::MatrixXd R) : R_(std::move(R)) {
  if (R_.rows() != R_.cols() || R_.rows() < 1) throw TrajectoryError("task frame: R must be square");
  if (!(R_.transpose() * R_).isIdentity(1e-9)) throw TrajectoryError("task frame: R is not orthonormal");
}

bool ConstantTaskFrame::evaluate(double, Eigen::Ref<Eigen::MatrixXd> R, Eigen::Ref<Eigen::MatrixXd> Omega) const {
  R = R_;
  Omega.setZero();
  return true;
}

PlanarTangentFrame::PlanarTangentFrame(std::shared_ptr<const Reference> path, double min_speed)
    : path_(std::move(path)), min_speed_(min_speed) {
  if (!path_ || path_->dim() != 2) throw TrajectoryError("planar tangent frame: needs a planar (2-d) reference");
  if (!(min_speed_ > 0)) throw TrajectoryError("planar tangent frame: min_speed must be > 0");
}

bool PlanarTangentFrame::evaluate(double t, Eigen::Ref<Eigen::MatrixXd> R, Eigen::Ref<Eigen::MatrixXd> Omega) const {
  Eigen::Vector2d p, v, a;
  Eigen::Map<Eigen::VectorXd> pm(p.data(), 2), vm(v.data(), 2), am(a.data(), 2);
  path_->evaluate(t, pm, vm, am);
  const double speed = v.norm();
  if (!(speed >= min_speed_)) return false;
  const Eigen::Vector2d x = v / speed;
  R << x[0], -x[1], x[1], x[0];
  const double omega = (v[0] * a[1] - v[1] * a[0]) / (speed * speed);
  Omega << 0, -omega, omega, 0;
  return true;
}

}  // namespace robosim::core
