// Slotine-Li adaptive tracking (seed 003 ex. 3), written from the exercise's text against the
// installed headers only, with the regressor Y of the plant's unknown part that the task gives:
//   e = q_d - q,  Lambda = KP / KD,  q'_r = q'_d + Lambda e,  q''_r = q''_d + Lambda e',  s = q'_r - q',
//   u = M q''_r + C q'_r + g + Y(q, q', q'_r, q''_r) rho_hat + KD s,   rho_hat' = Gamma Y^T s,
// with M, C, g of the controller model (the robot without its payload), publishing what robosim's
// slotine_li publishes (e_<dof>, s_<dof>; the state <coefficient>_hat).
// WRONG_REGRESSOR_TRANSPOSED: the adaptation law takes the regressor's rows in transposed (swapped)
// joint order, rho_hat' = Gamma (P Y)^T s with P = [0 1; 1 0]: joint 1's row meets joint 2's sliding
// variable. (Y itself, 2 x 4, in place of Y^T does not even type-check.)
#include <memory>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/plugin.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

class MySlotineLi : public robosim::core::Controller {
 public:
  MySlotineLi(const robosim::core::Task& task, VectorXd kp, VectorXd kd, VectorXd gamma, VectorXd rho0)
      : task_(task), kd_(std::move(kd)), gamma_(std::move(gamma)), rho0_(std::move(rho0)) {
    lambda_ = kp.cwiseQuotient(kd_);
    const long n = task.regressor->dofs(), r = static_cast<long>(task.regressor->coefficients().size());
    for (VectorXd* v : {&qd_, &vd_, &ad_, &e_, &s_, &vr_, &ar_, &cv_, &u_}) v->setZero(n);
    ys_.setZero(r);
    Y_.setZero(n, r);
  }
  std::string name() const override { return "my_slotine_li"; }
  robosim::core::CommandKind commandKind() const override { return robosim::core::CommandKind::kTorque; }
  robosim::core::ObservationRequest request() const override { return {{}, {}, true}; }  // C(q, q') v
  void configure(const robosim::core::ModelTerms& model) override {
    if (model.nv() != task_.regressor->dofs()) throw robosim::core::ConfigError("my_slotine_li: the regressor's dofs differ from the robot's");
    dofs_.clear();
    for (int i = 0; i < model.nv(); ++i) dofs_.push_back({model.dofName(i), model.dofUnit(i)});
  }
  std::vector<robosim::core::SignalSpec> state() const override {
    std::vector<robosim::core::SignalSpec> s;
    for (const std::string& c : task_.regressor->coefficients()) s.push_back({c + "_hat", "", "estimate of " + c});
    return s;
  }
  std::vector<robosim::core::SignalSpec> signals() const override {
    std::vector<robosim::core::SignalSpec> s;
    for (const auto& [name, unit] : dofs_) s.push_back({"e_" + name, unit, "tracking error q_d - q"});
    for (const auto& [name, unit] : dofs_) s.push_back({"s_" + name, unit + "/s", "sliding variable"});
    return s;
  }
  void reset(const robosim::core::Observation&, Eigen::Ref<VectorXd> rho) override {
    rho = rho0_.size() == rho.size() ? rho0_ : VectorXd::Constant(rho.size(), rho0_[0]);
  }
  void compute(const robosim::core::Observation& obs, const VectorXd& rho, robosim::core::ControllerOutput& out) override {
    const robosim::core::ModelTerms& T = *obs.model;
    task_.joint_reference->evaluate(obs.t, qd_, vd_, ad_);
    e_ = qd_ - obs.q;
    vr_ = vd_ + lambda_.cwiseProduct(e_);
    ar_ = ad_ + lambda_.cwiseProduct(vd_ - obs.qd);
    s_ = vr_ - obs.qd;
    task_.regressor->evaluate(obs.q, obs.qd, vr_, ar_, Y_);
    T.coriolisTimes(vr_, cv_);
    u_.noalias() = T.M() * ar_;
    u_ += cv_ + T.gravity() - T.passive() + kd_.cwiseProduct(s_);
    u_.noalias() += Y_ * rho;
    out.command.value = u_;
#ifdef WRONG_REGRESSOR_TRANSPOSED
    Y_.row(0).swap(Y_.row(1));
#endif
    ys_.noalias() = Y_.transpose() * s_;
    out.state_dot = gamma_.cwiseProduct(ys_);
    const long n = e_.size();
    out.signals.head(n) = e_;
    out.signals.tail(n) = s_;
  }

 private:
  robosim::core::Task task_;
  VectorXd kd_, gamma_, rho0_, lambda_;
  std::vector<std::pair<std::string, std::string>> dofs_;
  VectorXd qd_, vd_, ad_, e_, s_, vr_, ar_, cv_, u_, ys_;
  MatrixXd Y_;
};

VectorXd sized(const robosim::core::ParamSet& p, const std::string& key, long n) {
  const VectorXd v = p.vector(key);
  if (v.size() == 1) return VectorXd::Constant(n, v[0]);
  if (v.size() != n) throw robosim::core::ConfigError("my_slotine_li: " + key + " needs 1 or " + std::to_string(n) + " values");
  return v;
}

robosim::core::ControllerPlugin describe() {
  using robosim::core::ParamSpec;
  return {"my_slotine_li", "1.0", "Slotine-Li adaptive tracking, re-implemented outside robosim",
          {ParamSpec::vector("kp", {100}, "N m/rad | N/m", "diagonal of KP per joint").anySize(),
           ParamSpec::vector("kd", {20}, "N m s/rad | N s/m", "diagonal of KD per joint").anySize(),
           ParamSpec::vector("gamma", {1}, "", "diagonal of the adaptation gain Gamma").anySize().positive(),
           ParamSpec::vector("rho0", {0}, "", "initial estimate of the coefficients").anySize()},
          [](const robosim::core::Task& task, const robosim::core::ParamSet& p) -> std::unique_ptr<robosim::core::Controller> {
            if (!task.joint_reference || !task.regressor) {
              throw robosim::core::ConfigError("my_slotine_li needs a joint reference and a regressor of the unknown part");
            }
            const long n = task.regressor->dofs(), r = static_cast<long>(task.regressor->coefficients().size());
            return std::make_unique<MySlotineLi>(task, sized(p, "kp", n), sized(p, "kd", n), sized(p, "gamma", r),
                                                 sized(p, "rho0", r));
          },
          "slotine_li"};
}

}  // namespace

ROBOSIM_CONTROLLER_PLUGIN(describe)
