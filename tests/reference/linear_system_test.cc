#include "scenarios/reference/linear_system.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>

namespace robosim::reference {
namespace {

// Against a fine RK4 integration written here, independent of the matrix exponential.
TEST(AffineResponse, MatchesNumericalIntegration) {
  Eigen::Matrix3d A;
  A << 0, 1, 0, -20, -6.6, 10, -1, 0, 0;
  const Eigen::Vector3d b(0, 4.9, 0.5), x0(0.1, -0.2, 0.3);
  Eigen::Vector3d x = x0;
  const double h = 1e-4;
  auto f = [&](const Eigen::Vector3d& y) -> Eigen::Vector3d { return A * y + b; };
  for (int k = 0; k < 30000; ++k) {
    const Eigen::Vector3d k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2), k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((affineResponse(A, b, x0, 3.0) - x).norm(), 1e-10);
  EXPECT_LT((affineResponse(A, b, x0, 0.0) - x0).norm(), 1e-15);
}

// Along a log's times (a uniform grid rounded as a log writes it, a second trial starting again at
// 0, an uneven stretch) the propagated closed form is each time's own exponential, to rounding.
TEST(AffineResponses, AlongALogAgreeWithEachTimesOwnExponential) {
  Eigen::Matrix3d A;
  A << 0, 1, 0, -20, -6.6, 10, -1, 0, 0;
  const Eigen::Vector3d b(0, 4.9, 0.5), x0(0.1, -0.2, 0.3);
  std::vector<double> t;
  for (int k = 0; k <= 3000; ++k) t.push_back(k * 1e-3);        // trial 1
  for (int k = 0; k <= 1000; ++k) t.push_back(k * 2.5e-3);      // trial 2: again from 0, another step
  for (double s : {2.6, 2.61, 2.7, 2.71, 3.5}) t.push_back(s);  // uneven
  const Eigen::MatrixXd X = affineResponses(A, b, x0, t);
  ASSERT_EQ(X.cols(), static_cast<Eigen::Index>(t.size()));
  double worst = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    worst = std::max(worst, (X.col(static_cast<Eigen::Index>(k)) - affineResponse(A, b, x0, t[k])).norm());
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(X.col(3000).norm(), 0.1) << "a state that is not trivially zero";
}

TEST(PolynomialRoots, OfAKnownFactorization) {
  // (s + 1)(s - 2)(s^2 + 2 s + 5) = s^4 + s^3 + s^2 - 9 s - 10
  const Eigen::VectorXcd r = polynomialRoots({1, 1, 1, -9, -10});
  ASSERT_EQ(r.size(), 4);
  for (const std::complex<double> e : {std::complex<double>(-1, -2), {-1, 0}, {-1, 2}, {2, 0}}) {
    double nearest = INFINITY;
    for (Eigen::Index i = 0; i < r.size(); ++i) nearest = std::min(nearest, std::abs(r[i] - e));
    EXPECT_LT(nearest, 1e-12) << e;
  }
  EXPECT_NEAR(slowestRate(r), 2, 1e-12);
  EXPECT_THROW(polynomialRoots({0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace robosim::reference
