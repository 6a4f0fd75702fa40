// Kinematics of a planar chain of revolute joints about z (links l_1..l_n), written from the
// geometry, independent of MuJoCo:
//   p = sum_i l_i (cos phi_i, sin phi_i),  phi_i = q_1 + ... + q_i
//   J_{:,j} = sum_{i >= j} l_i (-sin phi_i, cos phi_i)
// and the inverse kinematics of the 2R (both elbows) and of any redundant chain (Newton).
#pragma once

#include <optional>

#include <Eigen/Dense>

namespace robosim::reference::planar_chain {

Eigen::Vector2d position(const Eigen::VectorXd& lengths, const Eigen::VectorXd& q);
Eigen::MatrixXd jacobian(const Eigen::VectorXd& lengths, const Eigen::VectorXd& q);  // (2 x n)
// Tip acceleration sum_i l_i (phï_i (-sin phi_i, cos phi_i) - phi̇_i^2 (cos phi_i, sin phi_i)).
Eigen::Vector2d acceleration(const Eigen::VectorXd& lengths, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd);
// Kinetic energy of a chain of uniform rods (centre of mass at l_i/2, mass m_i, inertia I_i about
// its centre normal to the plane): sum 1/2 m_i |v_ci|^2 + 1/2 I_i (q̇_1 + ... + q̇_i)^2.
double kineticEnergy(const Eigen::VectorXd& lengths, const Eigen::VectorXd& masses, const Eigen::VectorXd& inertias,
                     const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
// J^T (J J^T)^{-1}
Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& J);

// 2R: q2 = atan2(+-sqrt(1 - c2^2), c2), c2 = (|p|^2 - l1^2 - l2^2) / (2 l1 l2); q1 from the
// triangle. elbow_up picks q2 <= 0 (the elbow above the line from the base, for p in the first
// quadrant). Empty when p is out of reach.
std::optional<Eigen::Vector2d> inverse2R(double l1, double l2, const Eigen::Vector2d& p, bool elbow_up);

// Newton's method q <- q + J# (p - f(q)) from q_start; empty if it does not converge to tol.
std::optional<Eigen::VectorXd> inverseNewton(const Eigen::VectorXd& lengths, const Eigen::Vector2d& p,
                                             const Eigen::VectorXd& q_start, double tol_m = 1e-13);

}  // namespace robosim::reference::planar_chain
