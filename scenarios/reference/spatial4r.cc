#include "scenarios/reference/spatial4r.h"

#include <cmath>

namespace robosim::reference::spatial4r {

namespace {
struct Trig {
  double c1, s1, c2, s2, c3, s3, c23, s23;
  explicit Trig(const Eigen::Vector4d& q)
      : c1(std::cos(q[0])), s1(std::sin(q[0])), c2(std::cos(q[1])), s2(std::sin(q[1])), c3(std::cos(q[2])),
        s3(std::sin(q[2])), c23(std::cos(q[1] + q[2])), s23(std::sin(q[1] + q[2])) {}
};
}  // namespace

Eigen::Vector3d position(const Lengths& l, const Eigen::Vector4d& q) {
  const Trig t(q);
  const double r = l.a2 * t.c2 + l.a3 * t.c23 - l.d4 * t.s23;
  return {t.c1 * r, t.s1 * r, l.d1 - l.a2 * t.s2 - l.a3 * t.s23 - l.d4 * t.c23};
}

Eigen::Matrix<double, 3, 4> linearJacobian(const Lengths& l, const Eigen::Vector4d& q) {
  const Trig t(q);
  const double r = l.a2 * t.c2 + l.a3 * t.c23 - l.d4 * t.s23;
  const double h2 = l.a2 * t.s2 + l.a3 * t.s23 + l.d4 * t.c23, h3 = l.a3 * t.s23 + l.d4 * t.c23;
  Eigen::Matrix<double, 3, 4> J;
  J << -t.s1 * r, -t.c1 * h2, -t.c1 * h3, 0,  //
      t.c1 * r, -t.s1 * h2, -t.s1 * h3, 0,    //
      0, l.d4 * t.s23 - l.a3 * t.c23 - l.a2 * t.c2, l.d4 * t.s23 - l.a3 * t.c23, 0;
  return J;
}

Eigen::Matrix<double, 3, 4> angularJacobian(const Eigen::Vector4d& q) {
  const Trig t(q);
  Eigen::Matrix<double, 3, 4> J;
  J << 0, -t.s1, -t.s1, -t.c1 * t.s23,  //
      0, t.c1, t.c1, -t.s1 * t.s23,      //
      1, 0, 0, -t.c23;
  return J;
}

Eigen::Matrix3d rotation(const Eigen::Vector4d& q) {
  // 0R3 = Rz(q1) Rx(-pi/2) Rz(q2) Rz(q3) Rx(-pi/2), then Rz(q4).
  const auto Rz = [](double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); };
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Rz(q[0]) * Rx * Rz(q[1] + q[2]) * Rx * Rz(q[3]);
}

double linearJacobianDet(const Lengths& l, const Eigen::Vector4d& q) {
  const Trig t(q);
  return l.a2 * (l.a3 * t.s3 + l.d4 * t.c3) * (l.a2 * t.c2 + l.a3 * t.c23 - l.d4 * t.s23);
}

Eigen::Vector2d singularElbowAngles(const Lengths& l) {
  const double r = std::atan2(-l.d4, l.a3);
  return {std::remainder(r + M_PI, 2 * M_PI), r};
}

Eigen::Vector4d minimumNormAtZero(const Lengths& l, const Eigen::Vector3d& v) {
  return {v[1] / (l.a2 + l.a3), (l.a3 * v[0] / l.d4 - v[2]) / l.a2, (v[2] - (l.a2 + l.a3) * v[0] / l.d4) / l.a2, 0};
}

}  // namespace robosim::reference::spatial4r
