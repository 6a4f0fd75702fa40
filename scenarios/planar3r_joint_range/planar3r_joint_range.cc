// Scenario planar3r_joint_range (seed 000 ex. 1): the planar 3R with its tip held at the base,
// p = 0, descends the joint-range function H inside the self-motion manifold,
// q̇ = -alpha (I - J# J) ∇H. The links form an equilateral triangle turning about the base; the
// motion stops at q̄ = (0, ±2π/3, ±2π/3) where ∇H ≠ 0 but its projection vanishes.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/joint_references.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/planar_chain.h"

namespace robosim::scenarios {
namespace {

namespace chain = reference::planar_chain;
using Eigen::Vector3d;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class Planar3rJointRangeAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const Planar3rJointRangeAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}, {"q3", mjJNT_HINGE}});
    s.requirePlane(Eigen::Vector3d::UnitZ(), "the horizontal x-y plane", PlaneGravity::kNormalOrOff);
    const ParamSet& p = s.params;
    L_ = p.number("L"), Delta_ = p.number("Delta"), alpha_ = p.number("alpha");
    q0_ = p.vector("q0");
    // The task p = 0 is feasible only on the two triangle classes; a start off it is not the exercise.
    const double p0 = chain::position(VectorXd::Constant(3, L_), q0_).norm();
    if (!(p0 <= 1e-9 * L_)) {
      char msg[320];
      std::snprintf(msg, sizeof(msg),
                    "q0 puts the end effector at |p| = %.3g m, not at the origin the task holds: feasible starts are "
                    "(q1, 2.0943951023931953, 2.0943951023931953) (right arm) and (q1, -2.0943951023931953, "
                    "-2.0943951023931953) (left arm), 2pi/3 to 1e-9",
                    p0);
      throw ParamError(msg);
    }
    rate_ = alpha_ / (12 * Delta_ * Delta_);  // q1' = -alpha q1 / (12 Delta^2) on the manifold, P = diag(1, 0, 0)
    Plan plan;
    plan.task.command = core::CommandKind::kJointVelocity;
    core::PointTask& task = plan.task.point.emplace();
    task.axes = {0, 1};
    task.reference = std::make_shared<core::ConstantReference>(Eigen::Vector2d::Zero());
    plan.task.q_min = Vector3d::Constant(-Delta_);
    plan.task.q_max = Vector3d::Constant(Delta_);
    plan.controller = {"null_space_gradient"};
    plan.controller.set("alpha", alpha_).set("k_task", p.number("k_task"));
    plan.traced = {"ee", "link3"};
    plan.derived = {closedFormColumn("q1_cf", "rad", [self](double t, int) { return self->q1(t); }),
                    {"p_norm", "m", [](const Run& r) {
                       const auto x = r.series("ee_x"), y = r.series("ee_y");
                       std::vector<double> n(x.size());
                       for (size_t k = 0; k < x.size(); ++k) n[k] = std::hypot(x[k], y[k]);
                       return n;
                     }},
                    // The joint-range function and its gradient projected on the task's null space, of
                    // the plant's logged q (never the law's signals), so any controller is graded:
                    // H = 1/(2N) sum ((q_i - q̄_i) / (2 Delta))^2 with q̄ = 0, grad H = q / (12 Delta^2),
                    // P = I - J# J with J of the 3R written by hand.
                    {"H_q", "", [self](const Run& r) {
                       const auto q = r.series("q1"), q2 = r.series("q2"), q3 = r.series("q3");
                       std::vector<double> H(q.size());
                       for (size_t k = 0; k < q.size(); ++k) H[k] = self->H(Vector3d(q[k], q2[k], q3[k]));
                       return H;
                     }},
                    {"proj_gradH_q", "", [self](const Run& r) {
                       const auto q = r.series("q1"), q2 = r.series("q2"), q3 = r.series("q3");
                       std::vector<double> g(q.size());
                       for (size_t k = 0; k < q.size(); ++k) g[k] = self->projectedGradient(Vector3d(q[k], q2[k], q3[k]));
                       return g;
                     }}};
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    const double T = run.last().t();
    const Vector3d q_T = run.last().get({"q1", "q2", "q3"});
    const Vector3d q_cf(q1(T), q0_[1], q0_[2]);
    const double H_cf = q_cf.squaredNorm() / (24 * Delta_ * Delta_);
    const Vector3d grad_cf = q_cf / (12 * Delta_ * Delta_);
    r.value("arm_class", nlohmann::json(q0_[1] > 0 ? "right" : "left"));
    r.value("q_final", q_T);
    r.value("H_final", run.last()["H_q"]);
    // ∇H at the final state from its definition, 1/(N (2 Delta)^2) q (q̄ = 0).
    r.value("gradH_final", Vector3d(q_T / (12 * Delta_ * Delta_)));
    r.value("q_bar", Vector3d(0, q0_[1], q0_[2]));
    r.value("H_bar", (q0_[1] * q0_[1] + q0_[2] * q0_[2]) / (24 * Delta_ * Delta_));
    r.value("gradH_bar", Vector3d(Vector3d(0, q0_[1], q0_[2]) / (12 * Delta_ * Delta_)));
    const std::string manifold =
        "on the manifold p = 0 the projector is P = diag(1, 0, 0), so q1' = -alpha q1 / (12 Delta^2): "
        "q1 = q1(0) exp(-t alpha / (12 Delta^2)), q2, q3 constant";
    r.compareIdealVelocity(run, "q_final", q_cf, [](const Run& x) { return x.last().get({"q1", "q2", "q3"}); }, 1e-9, manifold);
    r.compareIdealVelocity(run, "q1_history", VectorXd::Zero(1), [this](const Run& x) {
      const auto t = x.series("t"), q = x.series("q1");
      double dev = 0;
      for (size_t k = 0; k < t.size(); ++k) dev = std::max(dev, std::abs(q[k] - q1(t[k])));
      return VectorXd::Constant(1, dev);
    }, 1e-9, "max over the run of |q1 - q1(0) exp(-t alpha / (12 Delta^2))|", std::abs(q1(0)));
    r.compareIdealVelocity(run, "H_final", VectorXd::Constant(1, H_cf), [](const Run& x) { return VectorXd::Constant(1, x.last()["H_q"]); },
              1e-9, "H = |q|^2 / (24 Delta^2) at the closed-form final state (H of the plant's final q)");
    r.compareIdealVelocity(run, "gradH_final", grad_cf, [this](const Run& x) {
      return VectorXd(x.last().get({"q1", "q2", "q3"}) / (12 * Delta_ * Delta_));
    }, 1e-9, "grad H = q / (12 Delta^2) at the closed-form final state");
    // Stopped with grad H != 0: the projected gradient is grad H's first entry, which decays with q1.
    r.value("proj_gradH_final", run.last()["proj_gradH_q"]);
    r.compareIdealVelocity(run, "proj_gradH_final", VectorXd::Constant(1, std::abs(grad_cf[0])),
              [](const Run& x) { return VectorXd::Constant(1, x.last()["proj_gradH_q"]); }, 1e-9,
              "|P grad H| = |q1| / (12 Delta^2) with P = diag(1, 0, 0): the motion stops while |grad H| stays "
              "|(0, q2, q3)| / (12 Delta^2) (P = I - J# J and grad H at the plant's final q)");

    // The tip's largest distance from where it started (the origin, up to the start's own offset).
    const auto drift = [](const Run& x) {
      const auto px = x.series("ee_x"), py = x.series("ee_y");
      double d = 0;
      for (size_t k = 0; k < px.size(); ++k) d = std::max(d, std::hypot(px[k] - px[0], py[k] - py[0]));
      return VectorXd::Constant(1, d);
    };
    r.value("max_ee_drift", drift(run)[0]);
    r.check("max_ee_drift", 0.0, drift(run)[0], 1e-9 * L_,
            "p' = J P (...) = 0 since J P = 0: the tip never leaves where it starts, the origin (largest |p(t) - p(0)| "
            "over the run; bound 1e-9 L for rounding and integration)");
    // The joint nearest its limit over the run: q1 decays monotonically, q2, q3 stay.
    double margin = INFINITY;
    for (const char* j : {"q1", "q2", "q3"}) {
      for (double q : run.series(j)) margin = std::min(margin, Delta_ - std::abs(q));
    }
    r.value("min_limit_margin", margin);
    const double margin_cf = Delta_ - q0_.cwiseAbs().maxCoeff();
    r.check("min_limit_margin", margin_cf, margin, 1e-9,
            "min(Delta - |q_i(0)|): |q1| decreases and q2, q3 are constant, so the joints stay inside [-Delta, Delta]");
  }

  Visuals visuals(const Run&) const override {
    Visuals v;
    // The start pose in grey, and the path of the second elbow (link 3's joint): the triangle
    // turns about the base while the tip stays at the origin.
    const VectorXd l = VectorXd::Constant(3, L_);
    Line start;
    start.points_W.push_back(Vector3d::Zero());
    for (int i = 1; i <= 3; ++i) {
      const Eigen::Vector2d p = chain::position(l.head(i), q0_.head(i));
      start.points_W.emplace_back(p[0], p[1], 0);
    }
    start.rgba = {0.45f, 0.45f, 0.45f, 0.6f};
    start.width_m = 0.02 * L_;
    v.lines = {start};
    v.trace = "link3";
    v.hud = {{"q1 [rad]", "q1"}, {"H", "H_q"}, {"|p| [m]", "p_norm"}};
    v.frame_points = {Vector3d(-1.1 * L_, -1.1 * L_, 0), Vector3d(1.1 * L_, 1.1 * L_, 0)};
    v.view = View::kTopDown;
    v.plots = {
        {"joints.png", "Joint angles (q1 -> 0, q2 and q3 stay)", "q [rad]",
         {{"q1", "q1", kMeasured, 0}, {"q2", "q2", kMeasured, 1}, {"q3", "q3", kMeasured, 2},
          {"q1 closed form", "q1_cf", kClosedForm, 0}}},
        {"joint_range_function.png", "Joint-range function H(q)", "H", {{"H", "H_q", kMeasured, 0}}},
        {"ee_drift.png", "End-effector distance from the origin |p(t)|", "|p| [m] (log scale)", {{"|p|", "p_norm", kMeasured, 0}}, "t [s]", true},
    };
    return v;
  }

 private:
  double q1(double t) const { return q0_[0] * std::exp(-rate_ * t); }
  double H(const Vector3d& q) const { return q.squaredNorm() / (24 * Delta_ * Delta_); }
  double projectedGradient(const Vector3d& q) const {
    const Eigen::MatrixXd J = chain::jacobian(VectorXd::Constant(3, L_), q);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - chain::pseudoInverse(J) * J;
    return (P * (q / (12 * Delta_ * Delta_))).norm();
  }

  double L_ = 1, Delta_ = 1, alpha_ = 1, rate_ = 0;
  VectorXd q0_;
};

class Planar3rJointRange final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"planar3r_joint_range", "000 ex. 1", "3R planar, equal links, horizontal plane", "models/planar3r.xml", "plant",
            "Planar 3R with its end effector held at the origin (the links form an equilateral triangle) minimizes\n"
            "the joint-range function H by the null-space gradient q' = -alpha P grad H: q1 -> 0 exponentially,\n"
            "q2 = q3 = +-2pi/3 stay, and the motion stops where grad H != 0 lies outside the null space.",
            10.0, 1e-3, {1.0, 2 * M_PI / 3, 2 * M_PI / 3}, {0, 0, 0}, true, 0.5, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("L", 1, "m", "length of each link").positive(),
        ParamSpec::number("Delta", 3 * M_PI / 4, "rad", "joint range [-Delta, Delta] of every joint").positive(),
        ParamSpec::number("alpha", 100, "1/s", "gradient step").positive(),
        ParamSpec::number("k_task", 0, "1/s", "task-error correction J# k e (0: the seed's law, drift uncorrected)")
            .nonNegative(),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    std::vector<Binding> b;
    for (int i = 1; i <= 3; ++i) b.push_back(Binding::planarLinkLength("L", i));
    for (const char* j : {"q1", "q2", "q3"}) b.push_back(Binding::symmetricJointRange("Delta", j));
    return b;
  }

  Plan plan(const Setup& s) const override { return planWith<Planar3rJointRangeAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makePlanar3rJointRange() { return std::make_unique<Planar3rJointRange>(); }

}  // namespace robosim::scenarios
