// A dynamic regressor of the part of a robot's dynamics that is linear in unknown coefficients:
//   M_u(q) a + C_u(q, q̇) v + g_u(q) = Y(q, q̇, v, a) rho,
// with C_u a factorization of the unknown part's Coriolis terms for which Ṁ_u - 2 C_u is
// skew-symmetric (what the Slotine-Li proof needs). Adaptive controllers estimate rho; an exercise
// states which part of its plant is unknown through one (core::Task::regressor).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace robosim::core {

class Regressor {
 public:
  virtual ~Regressor() = default;
  virtual int dofs() const = 0;  // n: rows of Y
  // One name per coefficient (columns of Y), used in signal names.
  virtual std::vector<std::string> coefficients() const = 0;
  // Y (n x r) at q (n), q̇ (n) for the velocity v (n) and acceleration a (n). Allocates nothing.
  virtual void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& v,
                        const Eigen::VectorXd& a, Eigen::MatrixXd& Y) const = 0;
};

}  // namespace robosim::core
