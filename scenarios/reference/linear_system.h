// Closed-form answers of linear time-invariant systems, independent of any simulator:
// the response of x' = A x + b by the matrix exponential, and polynomial roots.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace robosim::reference {

// x(t) of x' = A x + b, x(0) = x0 (A: n x n, b, x0: n), exactly as e^{A t} x0 + (int_0^t e^{A s} ds) b,
// both from one exponential of the augmented matrix [[A, b], [0, 0]] (Eigen's Pade scaling and squaring).
Eigen::VectorXd affineResponse(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x0, double t_s);

// x(t_k) at every time of `t_s` (n x K), the closed form along a log: where the times advance by
// one step h, one exponential of h and a matrix-vector product per sample (with a first-order
// correction for the rounding of each logged step, and a direct exponential every 256 samples, so
// rounding does not accumulate); any other time (a first, a trial's restart) by its own exponential.
// Agrees with affineResponse at each t_k to rounding.
Eigen::MatrixXd affineResponses(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x0,
                                const std::vector<double>& t_s);

// Roots of c[0] s^n + c[1] s^(n-1) + ... + c[n] (c[0] != 0): eigenvalues of the companion matrix.
Eigen::VectorXcd polynomialRoots(const std::vector<double>& coefficients_highest_first);

// Largest real part among the roots: the decay (< 0) or growth (> 0) rate of the slowest mode [1/s].
double slowestRate(const Eigen::VectorXcd& roots);

}  // namespace robosim::reference
