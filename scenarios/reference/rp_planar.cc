#include "scenarios/reference/rp_planar.h"

#include <cmath>

namespace robosim::reference::rp_planar {

Eigen::Vector2d position(const Eigen::Vector2d& q) {
  return {q[1] * std::cos(q[0]), q[1] * std::sin(q[0])};
}

Eigen::Matrix2d jacobian(const Eigen::Vector2d& q) {
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  Eigen::Matrix2d J;
  J << -q[1] * s, c,
        q[1] * c, s;
  return J;
}

Eigen::Vector2d jacobianDotQd(const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  return {-qd[0] * qd[0] * q[1] * c - 2 * qd[0] * qd[1] * s,
          -qd[0] * qd[0] * q[1] * s + 2 * qd[0] * qd[1] * c};
}

Eigen::Matrix2d inertia(const Params& p, const Eigen::Vector2d& q) {
  const double r = q[1] - p.dc2;
  Eigen::Matrix2d M;
  M << p.I1 + p.I2 + p.m2 * r * r, 0,
       0, p.m2;
  return M;
}

Eigen::Vector2d coriolis(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  const double r = q[1] - p.dc2;
  return {2 * p.m2 * r * qd[0] * qd[1], -p.m2 * r * qd[0] * qd[0]};
}

Eigen::Matrix2d pathFrame(const Eigen::Vector2d& Pi, const Eigen::Vector2d& Pf) {
  const Eigen::Vector2d t = (Pf - Pi).normalized();
  Eigen::Matrix2d R;
  R << t.x(), -t.y(),
       t.y(), t.x();
  return R;
}

double bangCoastBangAcceleration(double L, double V, double T) { return V * V / (T * V - L); }

Eigen::Vector2d taskFrameFLCommand(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                   const Eigen::Matrix2d& R, const Eigen::Vector2d& kp, const Eigen::Vector2d& kd,
                                   const Eigen::Vector2d& pd, const Eigen::Vector2d& vd, const Eigen::Vector2d& ad) {
  const Eigen::Matrix2d J = jacobian(q);
  const Eigen::Vector2d e_R = R.transpose() * (pd - position(q));
  const Eigen::Vector2d ed_R = R.transpose() * (vd - J * qd);
  const Eigen::Vector2d a = R.transpose() * ad + kd.cwiseProduct(ed_R) + kp.cwiseProduct(e_R);
  const Eigen::Vector2d aq = J.inverse() * (R * a - jacobianDotQd(q, qd));
  return inertia(p, q) * aq + coriolis(p, q, qd);
}

}  // namespace robosim::reference::rp_planar
