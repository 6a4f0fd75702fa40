#include "controllers/polar2r_payload_regressor.h"

#include <cmath>

#include "core/errors.h"

namespace robosim::controllers {

Polar2rPayloadRegressor::Polar2rPayloadRegressor(double a2, double g0) : a2_(a2), g0_(g0) {
  if (!(a2 > 0) || !std::isfinite(a2)) throw core::ConfigError("polar2r payload regressor: a2 must be > 0");
  if (!(g0 >= 0) || !std::isfinite(g0)) throw core::ConfigError("polar2r payload regressor: g0 must be >= 0");
}

void Polar2rPayloadRegressor::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& v,
                                       const Eigen::VectorXd& a, Eigen::MatrixXd& Y) const {
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]), sc = s2 * c2;
  Y(0, 0) = a[0];
  Y(0, 1) = c2 * c2 * a[0] - sc * (qd[1] * v[0] + qd[0] * v[1]);
  Y(0, 2) = 0;
  Y(0, 3) = 0;
  Y(1, 0) = 0;
  Y(1, 1) = sc * qd[0] * v[0];
  Y(1, 2) = a[1];
  Y(1, 3) = a2_ * g0_ * c2;
}

}  // namespace robosim::controllers
