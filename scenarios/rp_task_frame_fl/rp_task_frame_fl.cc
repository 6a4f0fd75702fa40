// Scenario rp_task_frame_fl (seed 000 ex. 2): the RP robot on a horizontal plane tracks a linear
// rest-to-rest path under task-frame feedback linearization; the tangential and normal errors
// must follow their decoupled linear dynamics exactly.
#include <cmath>
#include <optional>

#include "core/model_terms.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/rp_planar.h"
#include "scenarios/reference/second_order_response.h"

namespace robosim::scenarios {
namespace {

namespace rp = reference::rp_planar;
using Eigen::Vector2d;
using Eigen::VectorXd;

// One plan of the exercise: the path, its timing law and frame, the closed-form task errors.
class RpTaskFrameFLAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const RpTaskFrameFLAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_SLIDE, Eigen::Vector3d::UnitX()}});  // q2 along link 2's x
    s.requirePlane(Eigen::Vector3d::UnitZ(), "the horizontal x-y plane", PlaneGravity::kNormalOrOff);
    const ParamSet& p = s.params;
    Pi_ = p.vector("Pi"), Pf_ = p.vector("Pf"), q0_ = p.vector("q0"), qd0_ = p.vector("qd0");
    T_ = p.number("T"), V_ = p.number("V"), L_ = (Pf_ - Pi_).norm();
    phys_ = {p.number("m2"), p.number("dc2"), p.number("I1"), p.number("I2")};
    if (!(L_ > 0)) throw ParamError("Pi and Pf coincide: the path has zero length");
    bcb_ = p.text("timing_law") == "bang_coast_bang";
    if (bcb_) law_ = std::make_shared<core::BangCoastBang>(L_, V_, T_);
    else law_ = std::make_shared<core::Quintic>(L_, T_);
    R_ = rp::pathFrame(Pi_, Pf_);
    const Vector2d kp(p.number("kp_t"), p.number("kp_n")), kd(p.number("kd_t"), p.number("kd_n"));
    zeta_ = kd.array() / (2 * kp.array().sqrt());
    // Closed-form task errors from the initial state; the path starts at rest at Pi.
    const Vector2d e0 = R_.transpose() * (Pi_ - rp::position(q0_)), ed0 = R_.transpose() * (-rp::jacobian(q0_) * qd0_);
    et_.emplace(kp[0], kd[0], e0[0], ed0[0]);
    en_.emplace(kp[1], kd[1], e0[1], ed0[1]);

    reference_ = std::make_shared<core::LinearPath>(Pi_, Pf_, law_);
    Plan plan;
    core::PointTask& task = plan.task.point.emplace();
    task.axes = {0, 1};
    task.reference = reference_;
    task.task_frame = std::make_shared<core::ConstantTaskFrame>(R_);
    task.axis_names = {"t", "n"};
    plan.controller = {"task_frame_fl"};
    plan.controller.set("kp", kp).set("kd", kd);
    plan.traced = {"ee"};
    // What the checks and pictures read, from the plant's end effector and the task's reference
    // alone (never from what a controller publishes): p_d(t), the errors p_d - p in the world and
    // in the task frame, and their closed forms.
    const auto error = [self](int component) {
      return [self, component](const Run& r) {
        const auto t = r.series("t"), x = r.series("ee_x"), y = r.series("ee_y");
        std::vector<double> e(t.size());
        for (size_t k = 0; k < t.size(); ++k) {
          const Vector2d e_W = self->pd(t[k]) - Vector2d(x[k], y[k]);
          e[k] = component < 2 ? e_W[component] : (self->R_.transpose() * e_W)[component - 2];
        }
        return e;
      };
    };
    plan.derived = {closedFormColumn("ref_x", "m", [self](double t, int) { return self->pd(t)[0]; }),
                    closedFormColumn("ref_y", "m", [self](double t, int) { return self->pd(t)[1]; }),
                    {"err_x", "m", error(0)},
                    {"err_y", "m", error(1)},
                    {"err_t", "m", error(2)},
                    {"err_n", "m", error(3)},
                    closedFormColumn("e_t_cf", "m", [self](double t, int) { return self->et_->value(t); }),
                    closedFormColumn("e_n_cf", "m", [self](double t, int) { return self->en_->value(t); })};
    plan.reads = {"u_q1", "u_q2", "ee_x", "ee_y", "ref_x", "ref_y", "err_x", "err_y", "err_t", "err_n", "e_t_cf", "e_n_cf"};
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    const std::string regimes = std::string(et_->regimeName()) + " tangent, " + en_->regimeName() + " normal";
    // u(0) against the force the closed-form error dynamics imply: e_R''(0) from the solution of
    // eq. (6), p'' = p_d'' - R e_R'', q'' = J^-1 (p'' - J'q'), u = M q'' + c (hand-derived RP model).
    const Vector2d pdd_d = bcb_ ? Vector2d(rp::bangCoastBangAcceleration(L_, V_, T_) * (Pf_ - Pi_) / L_) : Vector2d::Zero();
    const Vector2d qdd = rp::jacobian(q0_).inverse() * (pdd_d - R_ * Vector2d(et_->acceleration(0), en_->acceleration(0)) -
                                                        rp::jacobianDotQd(q0_, qd0_));
    // Any law that gives the plant eq. (6)'s error dynamics applies this force at t = 0.
    const Vector2d u0_cf = rp::inertia(phys_, q0_) * qdd + rp::coriolis(phys_, q0_, qd0_), u0 = run.first().get({"u_q1", "u_q2"});
    r.value("u0", u0);
    r.check("u0", u0_cf, u0, 1e-9 * (1 + u0_cf.norm()),
            "M q'' + c of the RP Lagrangian, q'' from the closed-form solution of eq. (6) at t = 0 (the force any law "
            "realizing eq. (6) must apply)");
    // Both models carry the parameters: M(q0) of the plant and of the controller model.
    const Eigen::Matrix2d M = rp::inertia(phys_, q0_);
    VectorXd M_cf(8), M_sim(8);
    M_cf << Eigen::Map<const VectorXd>(M.data(), 4), Eigen::Map<const VectorXd>(M.data(), 4);
    M_sim << inertiaAt(run.plant()), inertiaAt(run.controllerModel());
    r.check("M_q0", M_cf, M_sim, 1e-9 * (1 + M.norm()),
            "M = diag(I1 + I2 + m2 (q2 - dc2)^2, m2) vs mj_fullM of the plant, then of the controller model");

    // At T/2 (the row nearest it): the plant's end effector against p_d - R e, e in closed form.
    const double t_half = T_ / 2;
    if (const auto row = run.at(t_half)) {
      const double t = row->t();
      const Vector2d eR_cf(et_->value(t), en_->value(t)), p = row->get({"ee_x", "ee_y"});
      const Vector2d pd = t == t_half ? Vector2d((Pi_ + Pf_) / 2) : this->pd(t);
      r.value("t_half", t);
      r.value("p_half", p);
      r.value("e_task_half", VectorXd(R_.transpose() * (this->pd(t) - p)));
      const auto at_half = [t](const Run& x) { return x.at(t)->get({"ee_x", "ee_y"}); };
      r.compare(run, "p_half", pd - R_ * eR_cf, at_half, 1e-8,
                "p_d(T/2) - R e(T/2), e from the closed-form solution of eq. (6) (" + regimes + ")");
    } else {
      r.value("p_half", nullptr);
      r.skip("p_half", "the run ends at " + core::shortNumber(run.last().t()) + " s, before T/2 = " + core::shortNumber(t_half) + " s");
    }
    // The whole history: the plant's task-frame error against the closed form at every row.
    const auto deviation = [this](const Run& x) {
      const auto t = x.series("t"), et = x.series("err_t"), en = x.series("err_n");
      double dev = 0;
      for (size_t k = 0; k < t.size(); ++k) {
        dev = std::max({dev, std::abs(et[k] - et_->value(t[k])), std::abs(en[k] - en_->value(t[k]))});
      }
      return VectorXd::Constant(1, dev);
    };
    r.value("e_task_max_dev", deviation(run)[0]);
    // The damping ratio of each task-frame error, e'' + kd e' + kp e = 0 (what a gain sweep is read against).
    r.value("zeta", zeta_);
    r.compare(run, "e_task_max_dev", VectorXd::Zero(1), deviation, 1e-8,
              "max over the run of |R^T (p_d - p) - closed form of eq. (6)| (" + regimes + ")",
              std::hypot(run.first()["err_t"], run.first()["err_n"]));  // the error it starts from

    if (!bcb_) {
      r.value("A", nullptr);
      r.value("Ts", nullptr);
      r.notApplicable("Ts", "timing_law = quintic has no constant-acceleration ramp");
      return;
    }
    // The ramp from the velocity profile's geometry, V Ts + V (T - 2 Ts) = L: Ts = T - L/V, A = V/Ts;
    // the generator's ramp ends where its speed first reaches V (bisection).
    const auto& bcb = static_cast<const core::BangCoastBang&>(*law_);
    r.value("A", bcb.acceleration());
    r.value("Ts", bcb.rampTime());
    double lo = 0, hi = T_ / 2, s, sd, sdd;
    for (int i = 0; i < 200; ++i) {
      law_->evaluate((lo + hi) / 2, s, sd, sdd);
      (sd < V_ * (1 - 1e-15) ? lo : hi) = (lo + hi) / 2;
    }
    r.check("Ts", T_ - L_ / V_, hi, 1e-9, "Ts = T - L/V vs the first time the generated speed reaches V");
  }

  Visuals visuals(const Run&) const override {
    Visuals v;
    const Eigen::Vector3d a(Pi_[0], Pi_[1], 0), b(Pf_[0], Pf_[1], 0);
    v.lines = {{{a, b}}};
    v.trace = "ee";
    v.marker_columns = {"ref_x", "ref_y", ""};
    v.hud = {{"e_t [m]", "err_t"}, {"e_n [m]", "err_n"}};
    v.frame_points = {a, b, Eigen::Vector3d::Zero()};
    v.view = View::kTopDown;
    v.plots = {
        {"task_error.png", "Task-frame errors (as seed 000 Figs. 4 and 5, left)", "error [m]",
         {{"e_t", "err_t", kMeasured, 0}, {"e_n", "err_n", kMeasured, 1},
          {"e_t closed form", "e_t_cf", kClosedForm, 0}, {"e_n closed form", "e_n_cf", kClosedForm, 1}}},
        {"cartesian_error.png", "Cartesian errors (as Figs. 4 and 5, centre)", "error [m]",
         {{"e_x", "err_x", kMeasured, 0}, {"e_y", "err_y", kMeasured, 1}}},
        {"position.png", "End-effector position (as Figs. 4 and 5, right)", "position [m]",
         {{"p_x", "ee_x", kMeasured, 0}, {"p_y", "ee_y", kMeasured, 1},
          {"p_d,x", "ref_x", kDesired, 0}, {"p_d,y", "ref_y", kDesired, 1}}},
        {"command.png", "Generalized force u = (tau, F)", "tau [N m], F [N]",
         {{"tau", "u_q1", kMeasured, 0}, {"F", "u_q2", kMeasured, 1}}},
    };
    return v;
  }

 private:
  // p_d(t) of the task's reference.
  Vector2d pd(double t) const {
    Vector2d x, xd, xdd;
    reference_->evaluate(t, x, xd, xdd);
    return x;
  }

  VectorXd inertiaAt(const mjModel* m) const {
    core::ModelTerms terms(m, {});
    terms.evaluate(q0_.data(), qd0_.data());
    return Eigen::Map<const VectorXd>(terms.M().data(), 4);
  }

  Vector2d Pi_, Pf_, q0_, qd0_;
  Vector2d zeta_;  // kd / (2 sqrt(kp)) along t and n
  double T_ = 0, V_ = 0, L_ = 0;
  bool bcb_ = true;
  rp::Params phys_{};
  std::shared_ptr<const core::TimingLaw> law_;
  std::shared_ptr<const core::Reference> reference_;
  Eigen::Matrix2d R_;
  std::optional<reference::SecondOrderResponse> et_, en_;
};

class RpTaskFrameFL final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"rp_task_frame_fl", "000 ex. 2", "RP planar, horizontal plane", "models/rp_planar.xml", "plant",
            "RP robot tracking a linear rest-to-rest path from Pi to Pf in T seconds under task-frame feedback\n"
            "linearization: the tangential and normal errors obey e'' + kd e' + kp e = 0, decoupled, in closed form.\n"
            "Any torque controller can be graded on it (--controller computed_torque): the checks read the plant.",
            3.0, 1e-3, {0, 2}, {0, 0}, false, 1, /*grades_any_controller=*/true};
  }

  // The exercise's data: path and timing law, the task-frame gains of eq. (6), the RP dynamic parameters.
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

  Plan plan(const Setup& s) const override { return planWith<RpTaskFrameFLAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeRpTaskFrameFL() { return std::make_unique<RpTaskFrameFL>(); }

}  // namespace robosim::scenarios
