#include "scenarios/modes.h"

#include <complex>
#include <stdexcept>
#include <vector>

#include "scenarios/reference/linear_system.h"

namespace robosim::scenarios {

Eigen::VectorXcd identifyModes(const std::vector<double>& y, double h, int n) {
  const int N = static_cast<int>(y.size());
  if (n < 1 || N < 3 * n) throw std::invalid_argument("identifyModes: too few samples for the order");
  // Rows k = 0 .. N-n-1:  y[k+n] = sum_j a_j y[k+n-j].
  Eigen::MatrixXd A(N - n, n);
  Eigen::VectorXd b(N - n);
  for (int k = 0; k < N - n; ++k) {
    for (int j = 1; j <= n; ++j) A(k, j - 1) = y[k + n - j];
    b[k] = y[k + n];
  }
  const Eigen::VectorXd a = A.colPivHouseholderQr().solve(b);
  // Roots of z^n - a_1 z^(n-1) - ... - a_n (the eigenvalues of its companion matrix).
  std::vector<double> c = {1.0};
  for (int j = 0; j < n; ++j) c.push_back(-a[j]);
  const Eigen::VectorXcd z = reference::polynomialRoots(c);
  Eigen::VectorXcd p(n);
  for (int i = 0; i < n; ++i) p[i] = std::log(z[i]) / h;
  return p;
}

Eigen::VectorXcd matchRoots(const Eigen::VectorXcd& expected, const Eigen::VectorXcd& identified) {
  Eigen::VectorXcd out = Eigen::VectorXcd::Constant(expected.size(), std::complex<double>(NAN, NAN));
  std::vector<bool> used(identified.size(), false);
  for (Eigen::Index i = 0; i < expected.size(); ++i) {
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < identified.size(); ++j) {
      if (used[j]) continue;
      if (best < 0 || std::abs(identified[j] - expected[i]) < std::abs(identified[best] - expected[i])) best = j;
    }
    if (best >= 0) {
      used[best] = true;
      out[i] = identified[best];
    }
  }
  return out;
}

Eigen::VectorXd interleaved(const Eigen::VectorXcd& z) {
  Eigen::VectorXd v(2 * z.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) {
    v[2 * i] = z[i].real();
    v[2 * i + 1] = z[i].imag();
  }
  return v;
}

}  // namespace robosim::scenarios
