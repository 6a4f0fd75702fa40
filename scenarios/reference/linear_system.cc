#include "scenarios/reference/linear_system.h"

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
