#include "scenarios/reference/polar2r.h"

#include <cmath>

namespace robosim::reference::polar2r {

namespace {
double B(const Params& p) {
  return p.m2 * p.a2 * p.a2 / 4 + p.I2y - p.I2x + p.mp * p.a2 * p.a2 + p.Ipy - p.Ipx;
}
}  // namespace

std::vector<DhRow> dhTable(const Params& p, const Eigen::Vector2d& q) {
  return {{M_PI / 2, 0, p.d1, q[0]}, {0, p.a2, 0, q[1]}};
}

Eigen::Matrix2d inertia(const Params& p, const Eigen::Vector2d& q) {
  const double c2 = std::cos(q[1]);
  Eigen::Matrix2d M;
  M << p.I1z + p.I2x + p.Ipx + B(p) * c2 * c2, 0,
       0, p.m2 * p.a2 * p.a2 / 4 + p.I2z + p.mp * p.a2 * p.a2 + p.Ipz;
  return M;
}

Eigen::Vector2d coriolis(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  const double sc = std::sin(q[1]) * std::cos(q[1]);
  return {-2 * B(p) * sc * qd[0] * qd[1], B(p) * sc * qd[0] * qd[0]};
}

Eigen::Vector2d gravity(const Params& p, const Eigen::Vector2d& q) {
  return {0, (p.m2 * p.a2 / 2 + p.mp * p.a2) * p.g0 * std::cos(q[1])};
}

Eigen::Matrix<double, 3, 2> tipJacobian(const Params& p, const Eigen::Vector2d& q) {
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  Eigen::Matrix<double, 3, 2> J;
  J << -p.a2 * c2 * s1, -p.a2 * s2 * c1,
        p.a2 * c2 * c1, -p.a2 * s2 * s1,
        0,               p.a2 * c2;
  return J;
}

Eigen::Matrix2d coriolisMatrix(const Params& p, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  const double b = B(p) * std::sin(q[1]) * std::cos(q[1]);
  Eigen::Matrix2d C;
  C << -b * qd[1], -b * qd[0],
        b * qd[0], 0;
  return C;
}

Eigen::Vector4d payloadCoefficients(const Params& p) {
  const double a2sq = p.a2 * p.a2;
  return {p.Ipx, p.Ipy + p.mp * a2sq - p.Ipx, p.Ipz + p.mp * a2sq, p.mp};
}

Eigen::Vector4d payloadParameters(const Eigen::Vector4d& rho, double a2) {
  const double a2sq = a2 * a2;
  // Ipx = rho1; m_p = rho4; Ipy = rho2 + Ipx - m_p a2^2; Ipz = rho3 - m_p a2^2.
  return {rho[0], rho[1] + rho[0] - a2sq * rho[3], rho[2] - a2sq * rho[3], rho[3]};
}

}  // namespace robosim::reference::polar2r
