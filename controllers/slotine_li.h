// Slotine-Li adaptive tracking (seed 003 ex. 3, eqs. (48)-(49)) for a robot whose dynamics is
// known up to a part linear in coefficients rho (a Regressor):
//   tau = M0(q) q̈r + C0(q, q̇) q̇r + g0(q) - passive0 + Y(q, q̇, q̇r, q̈r) rho_hat + KD s,
//   rho_hat' = Gamma Y^T s,
//   e = q_d - q,  Lambda = KD^-1 KP,  q̇r = q̇_d + Lambda e,  s = q̇r - q̇ = ė + Lambda e,
// so KD s = KP e + KD ė. The known part M0, C0 (Christoffel), g0 comes from the controller model
// (the robot without the unknown part); the estimates rho_hat are the controller's continuous
// state, integrated with the plant. With V = 1/2 s^T M s + e^T KP e + 1/2 rho~^T Gamma^-1 rho~,
// V' = -ė^T KD ė - e^T KP KD^-1 KP e <= 0.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/regressor.h"
#include "core/controller.h"
#include "core/reference.h"

namespace robosim::controllers {

struct SlotineLiParams {
  Eigen::VectorXd kp;     // (n) diagonal of KP [N m/rad | N/m]
  Eigen::VectorXd kd;     // (n) diagonal of KD [N m s/rad | N s/m], > 0
  Eigen::MatrixXd gamma;  // (r x r) adaptation gain, symmetric positive definite
  Eigen::VectorXd rho0;   // (r) initial estimate; empty: 0
  std::shared_ptr<const core::Reference> reference;  // q_d(t), dim n
  std::shared_ptr<const core::Regressor> regressor;        // the unknown part, r coefficients
};

class SlotineLi final : public core::Controller {
 public:
  // Throws core::ConfigError naming inconsistent sizes, non-positive gains or a Gamma that is
  // not symmetric positive definite.
  explicit SlotineLi(SlotineLiParams params);
  std::string name() const override { return "slotine_li"; }
  core::CommandKind commandKind() const override { return core::CommandKind::kTorque; }
  core::ObservationRequest request() const override { return {{}, {}, true}; }
  void configure(const core::ModelTerms& model) override;
  // <coefficient>_hat for each regressor coefficient
  std::vector<core::SignalSpec> state() const override;
  // e_<dof>, s_<dof>
  std::vector<core::SignalSpec> signals() const override;
  std::vector<double> breakpoints() const override { return p_.reference->breakpoints(); }
  void reset(const core::Observation& first, Eigen::Ref<Eigen::VectorXd> x0) override;
  void compute(const core::Observation& obs, const Eigen::VectorXd& rho_hat, core::ControllerOutput& out) override;

 private:
  SlotineLiParams p_;
  std::vector<std::string> dof_names_, dof_units_;
  Eigen::VectorXd lambda_;                        // (n) KP / KD
  Eigen::VectorXd qd_, vd_, ad_, e_, s_, v_, a_;  // (n) reference, errors, q̇r, q̈r
  Eigen::VectorXd known_, cv_;                    // (n) known-part torque, C0 q̇r
  Eigen::MatrixXd Y_;                             // (n x r)
  Eigen::VectorXd ys_;                            // (r) Y^T s
};

}  // namespace robosim::controllers
