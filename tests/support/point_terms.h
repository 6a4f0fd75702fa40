// The model terms of one point, as the model tests read them: core::ModelTerms with one frame,
// its linear Jacobian (3 x nv) and J̇q̇ (3).
#pragma once

#include <string>

#include <Eigen/Dense>

#include "core/model_terms.h"

namespace robosim::test {

class PointTerms {
 public:
  PointTerms(const mjModel* m, const std::string& point) : t_(m, {point}) {}
  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) { t_.evaluate(q.data(), qd.data()); }
  const Eigen::MatrixXd& M() const { return t_.M(); }
  const Eigen::VectorXd& bias() const { return t_.bias(); }
  const Eigen::Vector3d& p() const { return t_.frame(0).p; }
  Eigen::MatrixXd J() const { return t_.frame(0).J.topRows(3); }
  Eigen::Vector3d Jdot_qd() const { return t_.frame(0).Jdot_qd.head<3>(); }
  const core::ModelTerms& terms() const { return t_; }

 private:
  core::ModelTerms t_;
};

}  // namespace robosim::test
