#include "scenarios/reference/linear_system.h"

#include <cmath>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

namespace robosim::reference {

Eigen::VectorXd affineResponse(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x0, double t) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || b.size() != n || x0.size() != n) throw std::invalid_argument("affineResponse: inconsistent sizes");
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
  aug.topLeftCorner(n, n) = A * t;
  aug.topRightCorner(n, 1) = b * t;
  const Eigen::MatrixXd E = aug.exp();
  return E.topLeftCorner(n, n) * x0 + E.topRightCorner(n, 1);
}

Eigen::MatrixXd affineResponses(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x0,
                                const std::vector<double>& t) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || b.size() != n || x0.size() != n) throw std::invalid_argument("affineResponses: inconsistent sizes");
  constexpr size_t kAnchorEvery = 256;
  Eigen::MatrixXd X(n, static_cast<Eigen::Index>(t.size()));
  double h = 0;                     // the step the propagator (Phi, Gamma) advances by [s]; 0: none yet
  Eigen::MatrixXd Phi(n, n);        // e^{A h}
  Eigen::VectorXd Gamma(n), x(n);   // (int_0^h e^{A s} ds) b
  for (size_t k = 0; k < t.size(); ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    const double dt = k > 0 ? t[k] - t[k - 1] : 0;
    if (k % kAnchorEvery == 0 || !(dt > 0)) {
      X.col(c) = affineResponse(A, b, x0, t[k]);
      continue;
    }
    if (!(std::abs(dt - h) <= 1e-6 * h)) {  // a new step: its propagator, from one exponential
      h = dt;
      Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
      aug.topLeftCorner(n, n) = A * h;
      aug.topRightCorner(n, 1) = b * h;
      const Eigen::MatrixXd E = aug.exp();
      Phi = E.topLeftCorner(n, n);
      Gamma = E.topRightCorner(n, 1);
    }
    x.noalias() = Phi * X.col(c - 1);
    x += Gamma;
    // The logged step differs from h by rounding: x(t + dt) = x(t + h) + (dt - h) x'(t + h) + O((dt - h)^2).
    x += (dt - h) * (A * x + b);
    X.col(c) = x;
  }
  return X;
}

Eigen::VectorXcd polynomialRoots(const std::vector<double>& c) {
  if (c.size() < 2 || c[0] == 0) throw std::invalid_argument("polynomialRoots: degree >= 1 with a non-zero leading coefficient");
  const int n = static_cast<int>(c.size()) - 1;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) C(0, j) = -c[j + 1] / c[0];
  for (int i = 1; i < n; ++i) C(i, i - 1) = 1;
  return Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
}

double slowestRate(const Eigen::VectorXcd& roots) {
  double r = -INFINITY;
  for (Eigen::Index i = 0; i < roots.size(); ++i) r = std::max(r, roots[i].real());
  return r;
}

}  // namespace robosim::reference
