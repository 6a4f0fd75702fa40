// Regressor of unknown constant generalized forces (a load of unknown weight on a slider, a
// constant disturbance): Y = I (n x n), rho = the loads [N | N m]. The minimal adaptive case:
// with it the Slotine-Li loop on a linear plant is linear, so its answer is known in closed form.
#pragma once

#include "core/regressor.h"

namespace robosim::controllers {

class ConstantLoadRegressor final : public core::Regressor {
 public:
  explicit ConstantLoadRegressor(int dofs) : n_(dofs) {}
  int dofs() const override { return n_; }
  std::vector<std::string> coefficients() const override {
    std::vector<std::string> names;
    for (int i = 0; i < n_; ++i) names.push_back("load" + std::to_string(i + 1));
    return names;
  }
  void evaluate(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                Eigen::MatrixXd& Y) const override {
    Y.setIdentity();
  }

 private:
  int n_;
};

}  // namespace robosim::controllers
