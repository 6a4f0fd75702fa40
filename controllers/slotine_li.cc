#include "controllers/slotine_li.h"

#include "controllers/gains.h"
#include "core/errors.h"

namespace robosim::controllers {

namespace {
}  // namespace

SlotineLi::SlotineLi(SlotineLiParams params) : p_(std::move(params)) {
  if (!p_.regressor) throw core::ConfigError("slotine_li: no regressor");
  if (!p_.reference) throw core::ConfigError("slotine_li: no reference");
  const Eigen::Index n = p_.regressor->dofs(), r = static_cast<Eigen::Index>(p_.regressor->coefficients().size());
  requireGain("slotine_li", "kp", p_.kp, n);
  requireGain("slotine_li", "kd", p_.kd, n);
  if (!(p_.kp.minCoeff() > 0) || !(p_.kd.minCoeff() > 0)) throw core::ConfigError("slotine_li: kp and kd must be > 0");
  if (p_.gamma.rows() != r || p_.gamma.cols() != r) {
    throw core::ConfigError("slotine_li: Gamma must be " + std::to_string(r) + " x " + std::to_string(r) + " (one row per coefficient), got " +
                            std::to_string(p_.gamma.rows()) + " x " + std::to_string(p_.gamma.cols()));
  }
  if (!p_.gamma.allFinite() || !p_.gamma.isApprox(p_.gamma.transpose(), 1e-12) ||
      Eigen::LLT<Eigen::MatrixXd>(p_.gamma).info() != Eigen::Success) {
    throw core::ConfigError("slotine_li: Gamma must be symmetric positive definite");
  }
  if (p_.rho0.size() == 0) p_.rho0 = Eigen::VectorXd::Zero(r);
  requireGain("slotine_li", "rho0", p_.rho0, r);
  if (p_.reference->dim() != n) {
    throw core::ConfigError("slotine_li: reference has dimension " + std::to_string(p_.reference->dim()) + ", the regressor " + std::to_string(n));
  }
  lambda_ = p_.kp.cwiseQuotient(p_.kd);
  for (auto* v : {&qd_, &vd_, &ad_, &e_, &s_, &v_, &a_, &known_, &cv_}) v->setZero(n);
  Y_.setZero(n, r);
  ys_.setZero(r);
}

void SlotineLi::configure(const core::ModelTerms& model) {
  if (model.nv() != p_.regressor->dofs() || model.nq() != model.nv()) {
    throw core::ConfigError("slotine_li: the regressor has " + std::to_string(p_.regressor->dofs()) +
                            " dofs, the robot nq = " + std::to_string(model.nq()) + ", nv = " + std::to_string(model.nv()));
  }
  dof_names_.clear();
  dof_units_.clear();
  for (int i = 0; i < model.nv(); ++i) {
    if (!model.actuated()[i]) throw core::ConfigError("slotine_li needs every dof actuated; '" + model.dofName(i) + "' is passive");
    dof_names_.push_back(model.dofName(i));
    dof_units_.push_back(model.dofUnit(i));
  }
}

std::vector<core::SignalSpec> SlotineLi::state() const {
  std::vector<core::SignalSpec> s;
  for (const std::string& c : p_.regressor->coefficients()) s.push_back({c + "_hat", "", "estimate of " + c});
  return s;
}

std::vector<core::SignalSpec> SlotineLi::signals() const {
  std::vector<core::SignalSpec> s;
  for (size_t i = 0; i < dof_names_.size(); ++i) s.push_back({"e_" + dof_names_[i], dof_units_[i], "tracking error q_d - q"});
  for (size_t i = 0; i < dof_names_.size(); ++i) {
    s.push_back({"s_" + dof_names_[i], dof_units_[i] + "/s", "sliding variable ė + Lambda e"});
  }
  return s;
}

void SlotineLi::reset(const core::Observation&, Eigen::Ref<Eigen::VectorXd> x0) { x0 = p_.rho0; }

void SlotineLi::compute(const core::Observation& obs, const Eigen::VectorXd& rho_hat, core::ControllerOutput& out) {
  const core::ModelTerms& T = *obs.model;
  p_.reference->evaluate(obs.t, qd_, vd_, ad_);
  e_ = qd_ - obs.q;
  s_ = (vd_ - obs.qd) + lambda_.cwiseProduct(e_);
  v_ = vd_ + lambda_.cwiseProduct(e_);                    // q̇r
  a_ = ad_ + lambda_.cwiseProduct(vd_ - obs.qd);          // q̈r
  p_.regressor->evaluate(obs.q, obs.qd, v_, a_, Y_);
  T.coriolisTimes(v_, cv_);
  known_.noalias() = T.M() * a_;
  known_ += cv_ + T.gravity() - T.passive();
  out.command.value = known_;
  out.command.value.noalias() += Y_ * rho_hat;
  out.command.value += p_.kd.cwiseProduct(s_);
  ys_.noalias() = Y_.transpose() * s_;
  out.state_dot.noalias() = p_.gamma * ys_;
  const Eigen::Index n = e_.size();
  out.signals.head(n) = e_;
  out.signals.tail(n) = s_;
}

}  // namespace robosim::controllers
