#include "scenarios/reference/planar_chain.h"

#include <cmath>

namespace robosim::reference::planar_chain {

Eigen::Vector2d position(const Eigen::VectorXd& l, const Eigen::VectorXd& q) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double phi = 0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    phi += q[i];
    p += l[i] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
  }
  return p;
}

Eigen::MatrixXd jacobian(const Eigen::VectorXd& l, const Eigen::VectorXd& q) {
  const Eigen::Index n = q.size();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, n);
  double phi = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    phi += q[i];
    const Eigen::Vector2d d = l[i] * Eigen::Vector2d(-std::sin(phi), std::cos(phi));
    for (Eigen::Index j = 0; j <= i; ++j) J.col(j) += d;
  }
  return J;
}

Eigen::Vector2d acceleration(const Eigen::VectorXd& l, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd) {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  double phi = 0, omega = 0, omega_dot = 0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    phi += q[i];
    omega += qd[i];
    omega_dot += qdd[i];
    const Eigen::Vector2d radial(std::cos(phi), std::sin(phi)), tangent(-std::sin(phi), std::cos(phi));
    a += l[i] * (omega_dot * tangent - omega * omega * radial);
  }
  return a;
}

double kineticEnergy(const Eigen::VectorXd& l, const Eigen::VectorXd& m, const Eigen::VectorXd& I, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd) {
  // The velocity of each joint and centre, link by link.
  Eigen::Vector2d v_joint = Eigen::Vector2d::Zero();
  double phi = 0, omega = 0, T = 0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    phi += q[i];
    omega += qd[i];
    const Eigen::Vector2d dir(-std::sin(phi), std::cos(phi));  // d/dphi of (cos, sin)
    const Eigen::Vector2d v_c = v_joint + 0.5 * l[i] * omega * dir;
    T += 0.5 * m[i] * v_c.squaredNorm() + 0.5 * I[i] * omega * omega;
    v_joint += l[i] * omega * dir;
  }
  return T;
}

Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& J) {
  return J.transpose() * (J * J.transpose()).inverse();
}

std::optional<Eigen::Vector2d> inverse2R(double l1, double l2, const Eigen::Vector2d& p, bool elbow_up) {
  const double c2 = (p.squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (!(std::abs(c2) <= 1)) return std::nullopt;
  const double s2 = (elbow_up ? -1 : 1) * std::sqrt(1 - c2 * c2);
  const double q2 = std::atan2(s2, c2);
  const double q1 = std::atan2(p[1], p[0]) - std::atan2(l2 * s2, l1 + l2 * c2);
  return Eigen::Vector2d(std::remainder(q1, 2 * M_PI), q2);
}

std::optional<Eigen::VectorXd> inverseNewton(const Eigen::VectorXd& l, const Eigen::Vector2d& p,
                                             const Eigen::VectorXd& q_start, double tol) {
  Eigen::VectorXd q = q_start;
  for (int it = 0; it < 100; ++it) {
    const Eigen::Vector2d e = p - position(l, q);
    if (e.norm() < tol) return q;
    const Eigen::MatrixXd J = jacobian(l, q);
    const Eigen::Matrix2d JJt = J * J.transpose();
    if (!(std::abs(JJt.determinant()) > 1e-12)) return std::nullopt;
    // A damped first step keeps Newton inside its basin from a far start.
    const double step = std::min(1.0, 0.5 * l.sum() / e.norm());
    q += step * J.transpose() * JJt.inverse() * e;
  }
  return std::nullopt;
}

}  // namespace robosim::reference::planar_chain
