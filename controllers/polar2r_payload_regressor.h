// Minimal regressor of an unknown payload on a polar 2R robot (seed 003 ex. 3, eq. (50)): a
// rigid body with its centre of mass at the origin of DH frame 2 and a diagonal inertia in
// frame-2 axes, rho = (Ipx, Ipy + m_p a2^2 - Ipx, Ipz + m_p a2^2, m_p) (eq. (45)):
//   Y = [ a1   c2^2 a1 - s2 c2 (q̇2 v1 + q̇1 v2)   0    0
//         0    s2 c2 q̇1 v1                         a2   a2 g0 c2 ]    (a = acceleration argument)
// where the DH angles are the joint coordinates (q2 = 0: link 2 horizontal).
#pragma once

#include "core/regressor.h"

namespace robosim::controllers {

class Polar2rPayloadRegressor final : public core::Regressor {
 public:
  // a2_m: length of link 2 [m]; g0: gravity [m/s^2] (known geometry). Throws core::ConfigError.
  Polar2rPayloadRegressor(double a2_m, double g0);
  int dofs() const override { return 2; }
  std::vector<std::string> coefficients() const override { return {"rho1", "rho2", "rho3", "rho4"}; }
  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                Eigen::MatrixXd& Y) const override;

 private:
  double a2_, g0_;
};

}  // namespace robosim::controllers
