// Scenario energy_decay (seed 003 ex. 2a): the planar 3R in a vertical plane under
// tau = g(q) - (alpha/2) M(q) q̇: gravity is cancelled and the kinetic energy, taken from MuJoCo's
// own energy computation (mj_energyVel), follows T(0) exp(-alpha t).
#include <algorithm>
#include <cmath>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/mujoco_handles.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/planar_chain.h"

namespace robosim::scenarios {
namespace {

namespace chain = reference::planar_chain;
using Eigen::Vector3d;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class EnergyDecayAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const EnergyDecayAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}, {"q3", mjJNT_HINGE}});
    s.requirePlane(-Eigen::Vector3d::UnitY(), "the vertical x-z plane", PlaneGravity::kInPlane);
    alpha_ = s.params.number("alpha");
    L_ = s.params.number("L");
    const mjModel* plant = s.plant;
    // The link data the closed form needs, read once from the bound plant: masses and the rods'
    // inertia about their centres normal to the plane (the body's z axis).
    for (int i = 0; i < 3; ++i) {
      const int b = mj_name2id(plant, mjOBJ_BODY, ("link" + std::to_string(i + 1)).c_str());
      mass_[i] = plant->body_mass[b];
      inertia_[i] = plant->body_inertia[3 * b + 2];
    }
    Plan plan;
    plan.controller = {"energy_shaping"};
    plan.controller.set("alpha", alpha_);
    plan.traced = {"ee"};
    plan.derived = {kineticEnergyColumn("T", plant),
                    closedFormColumn("g_z", "m/s^2", [plant](double, int) { return plant->opt.gravity[2]; }),
                    {"T_cf", "J", [self](const Run& r) {
                       const auto t = r.series("t"), T = r.series("T");
                       std::vector<double> v(t.size());
                       for (size_t k = 0; k < t.size(); ++k) v[k] = T.front() * std::exp(-self->alpha_ * t[k]);
                       return v;
                     }}};
    plan.reads = {"u_q1", "u_q2", "u_q3"};  // the commands
    plan.own_law_reads = {{"T_model", "the kinetic energy T of the law's own model [J]"}};
    plan.own_law_checks = {"T_model"};
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    const Row first = run.first();
    const VectorXd q0 = first.get(run.qColumns()), qd0 = first.get(run.qdColumns());
    const double T0 = first["T"];
    r.value("T0", T0);
    const Vector3d l = Vector3d::Constant(L_);
    r.check("T0", chain::kineticEnergy(l, mass_, inertia_, q0, qd0), T0, 1e-12 * (1 + T0),
            "sum of 1/2 m |v_c|^2 + 1/2 I omega^2 of three uniform rods (by hand) vs MuJoCo's mj_energyVel at t = 0");
    r.value("T_final", run.last()["T"]);
    const double T_end = run.last().t();
    r.compare(run, "T_final", VectorXd::Constant(1, T0 * std::exp(-alpha_ * T_end)),
              [](const Run& x) { return VectorXd::Constant(1, x.last()["T"]); }, 1e-12 * (1 + T0),
              "T(0) exp(-alpha t_end) from eq. (2), T from MuJoCo's energy");
    // The largest relative deviation over the run, while T is still resolved (above 1e-9 T0).
    const auto dev = [this](const Run& x) {
      const auto t = x.series("t"), T = x.series("T");
      double d = 0;
      for (size_t k = 0; k < t.size(); ++k) {
        const double cf = T.front() * std::exp(-alpha_ * t[k]);
        if (cf > 1e-9 * T.front()) d = std::max(d, std::abs(T[k] - cf) / cf);
      }
      return VectorXd::Constant(1, d);
    };
    r.value("max_rel_dev", dev(run)[0]);
    r.compare(run, "max_rel_dev", VectorXd::Zero(1), dev, 1e-9,
              "max over the run of |T - T(0) exp(-alpha t)| / (T(0) exp(-alpha t)): Tdot = q'^T (tau - g) = -alpha T by "
              "the skew symmetry of Mdot - 2C (eq. 14-17)",
              1.0);
  }

  // The energy-shaping law's own view of T agrees with MuJoCo's (both models are the plant here).
  void evaluateOwnLaw(const Run& run, Report& r) const override {
    const double T0 = run.first()["T"];
    const auto Tm = run.series("T_model"), T = run.series("T");
    double diff = 0;
    for (size_t k = 0; k < T.size(); ++k) diff = std::max(diff, std::abs(Tm[k] - T[k]));
    r.check("T_model", 0.0, diff, 1e-12 * (1 + T0), "1/2 q'^T M q' from the controller's M vs mj_energyVel, every row");
  }

  Visuals visuals(const Run& run) const override {
    Visuals v;
    // Gravity drawn as a short downward segment beside the base.
    v.lines = downArrow(Vector3d(-0.8 * L_, 0, 0.6 * L_), 1.2 * L_, 0.03 * L_);  // gravity
    v.trace = "ee";
    v.hud = {{"T [J]", "T"}, {"T(0) e^-at [J]", "T_cf"}, {"g_z (the arrow) [m/s^2]", "g_z"}};
    v.frame_points = {Vector3d(-3 * L_, 0, -3 * L_), Vector3d(3 * L_, 0, 3 * L_)};
    v.view = View::kFront;
    v.plots = {
        {"kinetic_energy.png", "Kinetic energy (MuJoCo) and T(0) exp(-alpha t)", "T [J]",
         {{"T (mj_energyVel)", "T", kMeasured, 0}, {"T(0) exp(-alpha t)", "T_cf", kClosedForm, 1}}},
        {"kinetic_energy_log.png", "Kinetic energy, log scale", "T [J]",
         {{"T (mj_energyVel)", "T", kMeasured, 0}, {"T(0) exp(-alpha t)", "T_cf", kClosedForm, 1}}, "t [s]", true},
        {"torque.png", run.exerciseController() ? "Joint torques tau = g - (alpha/2) M q'" : "Joint torques (" + run.controllerName() + ")", "tau [N m]",
         {{"tau1", "u_q1", kMeasured, 0}, {"tau2", "u_q2", kMeasured, 1}, {"tau3", "u_q3", kMeasured, 2}}},
        {"joints.png", "Joint angles", "q [rad]",
         {{"q1", "q1", kMeasured, 0}, {"q2", "q2", kMeasured, 1}, {"q3", "q3", kMeasured, 2}}},
    };
    return v;
  }

 private:
  double alpha_ = 1, L_ = 1;
  Vector3d mass_ = Vector3d::Ones(), inertia_ = Vector3d::Ones();
};

class EnergyDecay final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"energy_decay", "003 ex. 2a", "3R planar, vertical plane (gravity -z)", "models/planar3r_vertical.xml", "plant",
            "Planar 3R in a vertical plane under tau = g(q) - (alpha/2) M(q) q': gravity is cancelled and the\n"
            "kinetic energy (MuJoCo's own, mj_energyVel) decays as T(0) exp(-alpha t).",
            3.0, 1e-3, {0.3, -0.5, 0.8}, {1, -1, 0.5}, false, 1, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("alpha", 2, "1/s", "decay rate of the kinetic energy").positive(),
        ParamSpec::number("L", 1, "m", "length of each link").positive(),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::planarLinkLength("L", 1), Binding::planarLinkLength("L", 2), Binding::planarLinkLength("L", 3)};
  }

  Plan plan(const Setup& s) const override { return planWith<EnergyDecayAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeEnergyDecay() { return std::make_unique<EnergyDecay>(); }

}  // namespace robosim::scenarios
