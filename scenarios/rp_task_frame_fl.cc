// Scenario rp_task_frame_fl (seed 000 ex. 2): the RP robot on a horizontal plane tracks a linear
// rest-to-rest path under task-frame feedback linearization; the tangential and normal errors
// must follow their decoupled linear dynamics exactly.
#include <cmath>
#include <optional>

#include "controllers/registry.h"
#include "core/model_terms.h"
#include "core/trajectory.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/rp_planar.h"
#include "scenarios/reference/second_order_response.h"

namespace robosim::scenarios {
namespace {

namespace rp = reference::rp_planar;
using Eigen::Vector2d;
using Eigen::VectorXd;

class RpTaskFrameFL final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"rp_task_frame_fl", "000 ex. 2", "RP planar, horizontal plane", "models/rp_planar.xml", "plant",
            "RP planar robot (seed 000 ex. 2) tracking a linear rest-to-rest path from Pi to Pf in T seconds\n"
            "(bang-coast-bang or quintic timing law) under task-frame feedback linearization: the tangential\n"
            "and normal errors obey e'' + kd e' + kp e = 0, decoupled. Checks compare u(0), p(T/2) and the\n"
            "whole error history with the closed-form solution of those equations.",
            3.0, 1e-3, {0, 2}, {0, 0}};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::vector("Pi", {2, 3}, "m", "path start point"),
        ParamSpec::vector("Pf", {-2, 0}, "m", "path end point"),
        ParamSpec::number("T", 2, "s", "motion time").positive(),
        ParamSpec::number("V", 3, "m/s", "cruise speed (bang_coast_bang)").positive(),
        ParamSpec::choice("timing_law", "bang_coast_bang", {"bang_coast_bang", "quintic"}, "timing law on the path"),
        ParamSpec::number("kp_t", 4, "1/s^2", "tangential proportional gain"),
        ParamSpec::number("kd_t", 4, "1/s", "tangential derivative gain"),
        ParamSpec::number("kp_n", 16, "1/s^2", "normal proportional gain"),
        ParamSpec::number("kd_n", 8, "1/s", "normal derivative gain"),
        ParamSpec::number("m2", 10, "kg", "mass of link 2").positive(),
        ParamSpec::number("dc2", 2.5, "m", "centre of mass of link 2, distance behind the end effector"),
        ParamSpec::number("I1", 20, "kg m^2", "inertia of link 1 about joint axis 1").positive(),
        ParamSpec::number("I2", 20, "kg m^2", "barycentric inertia of link 2 about z").positive(),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::bodyMass("m2", "link2"), Binding::bodyCom("dc2", "link2", Eigen::Vector3d(-1, 0, 0)),
            Binding::bodyInertia("I1", "link1"), Binding::bodyInertia("I2", "link2")};
  }

  Plan plan(const Setup& s) override {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_SLIDE}});
    const ParamSet& p = s.params;
    Pi_ = p.vector("Pi");
    Pf_ = p.vector("Pf");
    T_ = p.number("T");
    V_ = p.number("V");
    phys_ = {p.number("m2"), p.number("dc2"), p.number("I1"), p.number("I2")};
    const double L = (Pf_ - Pi_).norm();
    if (!(L > 0)) throw ParamError("Pi and Pf coincide: the path has zero length");
    bcb_ = p.text("timing_law") == "bang_coast_bang";
    std::shared_ptr<const core::TimingLaw> law;
    if (bcb_) law = std::make_shared<core::BangCoastBang>(L, V_, T_);
    else law = std::make_shared<core::Quintic>(L, T_);
    law_ = law;
    R_ = rp::pathFrame(Pi_, Pf_);
    kp_ = Vector2d(p.number("kp_t"), p.number("kp_n"));
    kd_ = Vector2d(p.number("kd_t"), p.number("kd_n"));

    // Closed-form task errors from the initial state; the path starts at rest at Pi.
    q0_ = p.vector("q0");
    qd0_ = p.vector("qd0");
    const Vector2d e0 = R_.transpose() * (Pi_ - rp::position(q0_));
    const Vector2d ed0 = R_.transpose() * (-rp::jacobian(q0_) * qd0_);
    et_cf_.emplace(kp_[0], kd_[0], e0[0], ed0[0]);
    en_cf_.emplace(kp_[1], kd_[1], e0[1], ed0[1]);

    controllers::TaskFrameFLParams c;
    c.frame = "ee";
    c.task_axes = {0, 1};
    c.R = R_;
    c.kp = kp_;
    c.kd = kd_;
    c.reference = std::make_shared<core::LinearPath>(Pi_, Pf_, law);
    c.axis_names = {"t", "n"};
    Plan plan;
    plan.controller = controllers::makeController("task_frame_fl", c);
    plan.traced = {"ee"};
    plan.derived = {closedFormColumn("e_t_cf", "m", [this](double t, int) { return et_cf_->value(t); }),
                    closedFormColumn("e_n_cf", "m", [this](double t, int) { return en_cf_->value(t); })};
    return plan;
  }

  void evaluate(const Run& run, Report& r) override {
    const std::string regimes = std::string(et_cf_->regimeName()) + " tangent, " + en_cf_->regimeName() + " normal";

    // u(0): the first command against the generalized force that the closed-form error dynamics
    // imply: e_R''(0) from the solution of eq. (6), p'' = p_d'' - R e_R'', q'' = J^-1 (p'' - J'q'),
    // u = M q'' + c with the hand-derived RP model.
    const Vector2d u0(run.first()["u_q1"], run.first()["u_q2"]);
    const Vector2d u0_cf = rp::inertia(phys_, q0_) * qddImplied() + rp::coriolis(phys_, q0_, qd0_);
    r.value("u0", u0);
    r.check("u0", u0_cf, u0, 1e-9 * (1 + u0_cf.norm()),
            "M q'' + c of the RP Lagrangian with q'' = J^-1 (p_d'' - R e_R''(0) - J'q'), e_R''(0) from the closed-form "
            "solution of eq. (6)");

    // The models carry the parameters: M(q0) of plant and controller model against the closed form.
    const Eigen::Matrix2d M_cf = rp::inertia(phys_, q0_);
    const VectorXd M_cf_v = Eigen::Map<const VectorXd>(M_cf.data(), 4);
    r.check("M_q0_plant", M_cf_v, inertiaAt(run.plant()), 1e-9 * (1 + M_cf.norm()),
            "closed form M = diag(I1 + I2 + m2 (q2 - dc2)^2, m2) vs MuJoCo mj_fullM of the plant");
    r.check("M_q0_controller_model", M_cf_v, inertiaAt(run.controllerModel()), 1e-9 * (1 + M_cf.norm()),
            "the same closed form vs mj_fullM of the controller model (parameters bound to both models)");

    // Half time: the plant's end effector against p_d(T/2) - R e(T/2); p_d(T/2) is the path's
    // midpoint for either symmetric rest-to-rest law.
    const double t_half = T_ / 2;
    const auto half = [t_half](const Run& x) {
      const auto row = x.at(t_half);
      return row ? row->get({"ee_x", "ee_y"}) : VectorXd::Constant(2, NAN);
    };
    if (const auto row = run.at(t_half)) {
      // The row nearest T/2 (exactly T/2 when dt divides it; else p_d there is the logged reference).
      const double t = row->t();
      const Vector2d eR_cf(et_cf_->value(t), en_cf_->value(t));
      const Vector2d pd = t == t_half ? Vector2d((Pi_ + Pf_) / 2) : Vector2d(row->get({"pd_x", "pd_y"}));
      const Vector2d p_cf = pd - R_ * eR_cf;
      const Vector2d p = half(run);
      const Vector2d eR = R_.transpose() * (row->get({"pd_x", "pd_y"}) - p);
      const Run::Tolerance tol = run.tolerance(half, 1e-8);
      r.value("t_half", t);
      r.value("p_half", VectorXd(p));
      r.value("e_task_half", VectorXd(eR));
      r.check("p_half", p_cf, p, tol.tol, "(Pi + Pf)/2 - R e(T/2), e from the closed-form solution of eq. (6) (" +
                                              regimes + "); " + tol.how);
      r.check("e_task_half", eR_cf, eR, tol.tol, "closed-form solution of eq. (6) at T/2; " + tol.how);
    } else {
      const std::string why = "the run ends at " + std::to_string(run.last().t()) + " s, before T/2 = " +
                              std::to_string(t_half) + " s";
      r.value("p_half", nullptr);
      r.value("e_task_half", nullptr);
      r.skip("p_half", why);
      r.skip("e_task_half", why);
    }

    // The whole history: the plant's task-frame error against the closed form at every row.
    const auto deviation = [this](const Run& x) {
      double dev = 0;
      const auto t = x.series("t"), px = x.series("ee_x"), py = x.series("ee_y"), dx = x.series("pd_x"),
                 dy = x.series("pd_y");
      for (size_t k = 0; k < t.size(); ++k) {
        const Vector2d e = R_.transpose() * Vector2d(dx[k] - px[k], dy[k] - py[k]);
        dev = std::max({dev, std::abs(e[0] - et_cf_->value(t[k])), std::abs(e[1] - en_cf_->value(t[k]))});
      }
      return VectorXd::Constant(1, dev);
    };
    const double dev = deviation(run)[0];
    const Run::Tolerance tol = run.tolerance(deviation, 1e-8);
    r.value("e_task_max_dev", dev);
    r.check("e_task_max_dev", 0.0, dev, tol.tol,
            "max over the run of |R^T (p_d - p) - closed form of eq. (6)| (" + regimes + "); " + tol.how);

    if (bcb_) {
      // The generator's acceleration by a central second difference inside the ramp, and its ramp
      // end as the first time its speed reaches V (bisection), against A = V^2/(T V - L), Ts = V/A.
      const double L = (Pf_ - Pi_).norm(), A_cf = rp::bangCoastBangAcceleration(L, V_, T_), Ts_cf = V_ / A_cf;
      const double tm = Ts_cf / 2, h = Ts_cf / 100;
      double s0, s1, s2, sd, sdd;
      law_->evaluate(tm - h, s0, sd, sdd);
      law_->evaluate(tm, s1, sd, sdd);
      law_->evaluate(tm + h, s2, sd, sdd);
      const double A_fd = (s2 - 2 * s1 + s0) / (h * h);
      double lo = 0, hi = T_ / 2;
      for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        law_->evaluate(mid, s0, sd, sdd);
        (sd < V_ * (1 - 1e-15) ? lo : hi) = mid;
      }
      const auto& bcb = static_cast<const core::BangCoastBang&>(*law_);
      r.value("A", bcb.acceleration());
      r.value("Ts", bcb.rampTime());
      r.check("A", A_cf, A_fd, 1e-6 * A_cf,
              "A = V^2 / (T V - L) vs second difference of the generated sigma(t)");
      r.check("Ts", Ts_cf, hi, 1e-9, "Ts = V / A vs first time the generated speed reaches V");
    } else {
      r.value("A", nullptr);
      r.value("Ts", nullptr);
      r.notApplicable("A", "timing_law = quintic has no constant-acceleration ramp");
      r.notApplicable("Ts", "timing_law = quintic has no constant-acceleration ramp");
    }
  }

  Visuals visuals(const Run&) const override {
    using S = PlotSeries::Style;
    Visuals v;
    v.lines.push_back({{Eigen::Vector3d(Pi_[0], Pi_[1], 0), Eigen::Vector3d(Pf_[0], Pf_[1], 0)}});
    v.trace = "ee";
    v.marker_columns = {"pd_x", "pd_y", ""};
    v.hud = {{"e_t [m]", "e_t"}, {"e_n [m]", "e_n"}};
    v.frame_points = {Eigen::Vector3d(Pi_[0], Pi_[1], 0), Eigen::Vector3d(Pf_[0], Pf_[1], 0), Eigen::Vector3d::Zero()};
    v.view = View::kTopDown;
    v.plots = {
        {"task_error.png", "Task-frame errors (seed 000 Fig. 4 left)", "error [m]",
         {{"e_t", "e_t", S::kMeasured, 0}, {"e_n", "e_n", S::kMeasured, 1},
          {"e_t closed form", "e_t_cf", S::kClosedForm, 0}, {"e_n closed form", "e_n_cf", S::kClosedForm, 1}}},
        {"cartesian_error.png", "Cartesian errors (Fig. 4 centre)", "error [m]",
         {{"e_x", "e_x", S::kMeasured, 0}, {"e_y", "e_y", S::kMeasured, 1}}},
        {"position.png", "End-effector position (Fig. 4 right)", "position [m]",
         {{"p_x", "ee_x", S::kMeasured, 0}, {"p_y", "ee_y", S::kMeasured, 1},
          {"p_d,x", "pd_x", S::kDesired, 0}, {"p_d,y", "pd_y", S::kDesired, 1}}},
        {"command.png", "Generalized force u = (tau, F)", "tau [N m], F [N]",
         {{"tau", "u_q1", S::kMeasured, 0}, {"F", "u_q2", S::kMeasured, 1}}},
    };
    return v;
  }

 private:
  // q''(0) implied by the closed-form error dynamics (see evaluate()).
  Vector2d qddImplied() const {
    const double L = (Pf_ - Pi_).norm();
    const Vector2d pdd_d = bcb_ ? Vector2d(rp::bangCoastBangAcceleration(L, V_, T_) * (Pf_ - Pi_) / L) : Vector2d::Zero();
    const Vector2d edd_R(et_cf_->acceleration(0), en_cf_->acceleration(0));
    const Vector2d pdd = pdd_d - R_ * edd_R;
    return rp::jacobian(q0_).inverse() * (pdd - rp::jacobianDotQd(q0_, qd0_));
  }

  VectorXd inertiaAt(const mjModel* m) const {
    core::ModelTerms terms(m, {});
    terms.evaluate(q0_.data(), qd0_.data());
    return Eigen::Map<const VectorXd>(terms.M().data(), 4);
  }

  Vector2d Pi_, Pf_, q0_, qd0_, kp_, kd_;
  double T_ = 0, V_ = 0;
  bool bcb_ = true;
  rp::Params phys_{};
  std::shared_ptr<const core::TimingLaw> law_;
  Eigen::Matrix2d R_;
  std::optional<reference::SecondOrderResponse> et_cf_, en_cf_;
};

}  // namespace

std::unique_ptr<Scenario> makeRpTaskFrameFL() { return std::make_unique<RpTaskFrameFL>(); }

}  // namespace robosim::scenarios
