// Scenario polar2r_adaptive (seed 003 ex. 3): a polar 2R robot carrying an unknown payload tracks
// a joint trajectory under Slotine-Li adaptive control with the minimal regressor of the payload
// (four coefficients, the controller's integrated state). The known part of the dynamics comes
// from the model without payload; only the plant carries the payload. Checked: tracking converges
// (q_d - q from the plant and the task's reference, so any torque controller is graded); for the
// adaptive law also: the Lyapunov function never increases and obeys its identity
// V(t) - V(0) = -int W, and with a rich excitation the estimates converge to the true coefficients.
#include <cmath>

#include "controllers/polar2r_payload_regressor.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/joint_references.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/polar2r.h"

namespace robosim::scenarios {
namespace {

namespace pr = reference::polar2r;
using Eigen::Vector2d;
using Eigen::Vector4d;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class Polar2rAdaptiveAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const Polar2rAdaptiveAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}});
    const ParamSet& p = s.params;
    KP_ = p.vector("KP");
    KD_ = p.vector("KD");
    gamma_ = p.vector("Gamma");
    truth_.mp = p.number("m_p");
    const VectorXd Ip = p.vector("I_p");
    truth_.Ipx = Ip[0];
    truth_.Ipy = Ip[1];
    truth_.Ipz = Ip[2];
    rho_ = pr::payloadCoefficients(truth_);
    rich_ = p.text("excitation") == "rich";
    using Term = core::SinusoidReference::Term;
    reference_ = rich_ ? std::make_shared<core::SinusoidReference>(
                             Vector2d(0, 0.3), std::vector<Term>{{0, 1.5, 1.0, 0}, {0, 0.6, 2.7, 0.5},
                                                                 {1, 0.7, 1.9, 0.2}, {1, 0.35, 4.3, 0}})
                       : std::make_shared<core::SinusoidReference>(Vector2d(0, 0.3), std::vector<Term>{{0, 1.5, 1.0, 0}});

    // Known geometry of the controller's own model: a2 = the tip's distance from joint 2 (a site in
    // the MJCF, a body in the URDF twin).
    const mjModel* cm = s.controller_model;
    const int site = mj_name2id(cm, mjOBJ_SITE, "tip"), body = mj_name2id(cm, mjOBJ_BODY, "tip");
    if (site < 0 && body < 0) throw core::ModelError("the controller model has no site or body 'tip' (DH frame 2)");
    a2_ = Eigen::Map<const Eigen::Vector3d>(site >= 0 ? cm->site_pos + 3 * site : cm->body_pos + 3 * body).norm();
    truth_.a2 = a2_;
    const double g0 = Eigen::Map<const Eigen::Vector3d>(s.controller_model->opt.gravity).norm();
    truth_.g0 = g0;

    Plan plan;
    plan.task.joints = {"q1", "q2"};
    plan.task.joint_reference = reference_;
    plan.task.regressor = std::make_shared<controllers::Polar2rPayloadRegressor>(a2_, g0);
    plan.controller = {"slotine_li"};
    plan.controller.set("kp", KP_).set("kd", KD_).set("gamma", gamma_).set("rho0", p.vector("rho0"));
    plan.traced = {"tip"};
    // The tracking error q_d(t) - q of the plant against the task's reference, whichever law runs; the
    // Lyapunov function and its identity from the adaptive law's estimates (its own runs only).
    plan.derived = {{"err_q1", "rad", [self](const Run& r) { return self->trackingError(r, 0); }},
                    {"err_q2", "rad", [self](const Run& r) { return self->trackingError(r, 1); }},
                    {"V", "J", [self](const Run& r) { return self->lyapunov(r); }, true},
                    {"V_identity", "J", [self](const Run& r) { return self->lyapunovIdentity(r); }, true},
                    // Derived columns are added in order: V and V_identity are in the log by now.
                    {"V_residual", "J", [](const Run& r) {
                       auto a = r.series("V");
                       const auto b = r.series("V_identity");
                       for (size_t k = 0; k < a.size(); ++k) a[k] -= b[k];
                       return a;
                     }, true}};
    for (int k = 0; k < 4; ++k) {
      const double rk = rho_[k];
      plan.derived.push_back(closedFormColumn("rho" + std::to_string(k + 1), "", [rk](double, int) { return rk; }));
    }
    plan.own_law_reads = {{"e_q1", "the tracking error q_d - q of joint 1 [rad]"}, {"e_q2", "the tracking error of joint 2 [rad]"},
                           {"s_q1", "the sliding variable e' + Lambda e of joint 1 [rad/s]"},
                           {"s_q2", "the sliding variable of joint 2 [rad/s]"},
                           {"rho1_hat", "the estimate of rho_1 [kg m^2]"}, {"rho2_hat", "the estimate of rho_2 [kg m^2]"},
                           {"rho3_hat", "the estimate of rho_3 [kg m^2]"}, {"rho4_hat", "the estimate of rho_4 = m_p [kg]"}};
    plan.own_law_checks = {"lyapunov_max_increase", "lyapunov_identity", "rho_converges"};
    return plan;
  }

  // A run that diverged is graded on what it logged up to there: a wrong adaptation law shows itself
  // in V rising before the state blows up.
  bool evaluatesFailedRuns() const override { return true; }

  void evaluate(const Run& run, Report& r) const override {
    if (!run.completed()) {
      if (!run.empty()) trackingCheck(run, r, divergedAt(run));
      return;
    }
    const Row end = run.last();
    const Vector2d e_final = end.get({"err_q1", "err_q2"});
    r.value("e_final", VectorXd(e_final));
    r.value("rho_true", VectorXd(rho_));
    r.value("pi_true", VectorXd(Vector4d(truth_.Ipx, truth_.Ipy, truth_.Ipz, truth_.mp)));
    trackingCheck(run, r);
    // The adaptive law's own (evaluateOwnLaw); another law has no estimates.
    r.value("rho_hat_final", nullptr);
    r.value("pi_hat_final", nullptr);
    r.value("estimate_error_final", nullptr);
  }

  // The Slotine-Li law's: its estimates and its Lyapunov function.
  void evaluateOwnLaw(const Run& run, Report& r) const override {
    if (!run.completed()) {
      if (!run.empty()) divergedLyapunov(run, r);
      return;
    }
    const Row end = run.last();
    const Vector4d rho_hat = end.get({"rho1_hat", "rho2_hat", "rho3_hat", "rho4_hat"});
    r.value("rho_hat_final", VectorXd(rho_hat));
    r.value("pi_hat_final", VectorXd(pr::payloadParameters(rho_hat, a2_)));
    // The final estimation error in one number: the worst coefficient's relative error (what
    // rho_converges bounds by 1 % under persistent excitation).
    r.value("estimate_error_final", (rho_hat.cwiseQuotient(rho_) - Vector4d::Ones()).cwiseAbs().maxCoeff());

    // V along the run: never increasing, and V(t) - V(0) = -int_0^t W (the seed's eq. (52) worked out).
    const auto V = run.series("V"), Vi = run.series("V_identity");
    double max_increase = -INFINITY, identity_dev = 0;
    for (size_t k = 0; k + 1 < V.size(); ++k) max_increase = std::max(max_increase, V[k + 1] - V[k]);
    for (size_t k = 0; k < V.size(); ++k) identity_dev = std::max(identity_dev, std::abs(V[k] - Vi[k]));
    r.value("lyapunov_max_increase", max_increase);
    r.value("lyapunov_identity_dev", identity_dev);
    // Between two rows V changes by -int W over the step: it can only rise by integration error.
    const Run::Tolerance tol_inc = run.tolerance(
        [this](const Run& x) {
          const auto a = lyapunov(x);
          double m = 0;
          for (size_t k = 0; k + 1 < a.size(); ++k) m = std::max(m, a[k + 1] - a[k]);
          return VectorXd::Constant(1, m);
        },
        1e-9 * (1 + V.front()));
    r.check("lyapunov_max_increase", 0.0, std::max(0.0, max_increase), tol_inc.tol,
            "V = 1/2 s^T M s + e^T KP e + 1/2 rho~^T Gamma^-1 rho~ (true M with payload, hand-derived) never "
            "increases: V' = -W <= 0 (seed 003 eqs. (51)-(52)); tolerance 1e-9 V(0); " + tol_inc.how);
    // The identity's residual is dominated by the quadrature of W: 10x its Richardson estimate.
    const Run::Tolerance tol_id = run.tolerance(
        [this](const Run& x) {
          const auto a = lyapunov(x), b = lyapunovIdentity(x);
          double dev = 0;
          for (size_t k = 0; k < a.size(); ++k) dev = std::max(dev, std::abs(a[k] - b[k]));
          return VectorXd::Constant(1, dev);
        },
        1e-9 * (1 + V.front()) + 10 * quadratureError(run));
    r.check("lyapunov_identity", 0.0, identity_dev, tol_id.tol,
            "max over the run of |V(t) - (V(0) - int_0^t W dt)|, W = e'^T KD e' + e^T KP KD^-1 KP e (Simpson's rule); "
            "tolerance 1e-9 V(0) + 10x the quadrature's Richardson error; " + tol_id.how);

    const auto estimates = [this](const Run& x) {
      return VectorXd(x.last().get({"rho1_hat", "rho2_hat", "rho3_hat", "rho4_hat"}).cwiseQuotient(VectorXd(rho_)));
    };

    if (rich_) {
      const Run::Tolerance tol = run.tolerance(estimates, 1e-2);
      r.check("rho_converges", Vector4d::Ones(), rho_hat.cwiseQuotient(rho_), tol.tol,
              "rho_hat / rho with the true coefficients rho = T pi (seed 003 eq. (45), from the payload's kinetic and "
              "potential energy), under persistent excitation: each within 1%; " + tol.how);
    } else {
      r.notApplicable("rho_converges", "excitation = single is not persistently exciting: the estimates need not converge");
    }
  }

  Visuals visuals(const Run& run) const override {
    Visuals v;
    v.trace = "tip";
    v.trace_window_s = 3;
    const bool own = run.exerciseController();
    v.hud = {{"e1 [rad]", "err_q1"}, {"e2 [rad]", "err_q2"}};
    if (own) v.hud.push_back({"m_p hat [kg]", "rho4_hat"});
    v.view = View::kOblique;
    v.frame_points = {Eigen::Vector3d(-0.7, -0.7, 0), Eigen::Vector3d(0.7, 0.7, 1.1)};
    v.plots = {
        {"tracking_error.png",
         "Tracking error q_d - q (seed 003 ex. 3" + std::string(own ? ")" : ", " + run.controllerName() + ")"), "e [rad]",
         {{"e_1", "err_q1", kMeasured, 0}, {"e_2", "err_q2", kMeasured, 1}}},
        {"estimates.png", "Estimates rho_hat against the true rho", "rho [kg m^2 (1-3), kg (4)]",
         {{"rho1_hat", "rho1_hat", kMeasured, 0}, {"rho2_hat", "rho2_hat", kMeasured, 1},
          {"rho3_hat", "rho3_hat", kMeasured, 2}, {"rho4_hat", "rho4_hat", kMeasured, 3},
          {"rho1", "rho1", kDesired, 0}, {"rho2", "rho2", kDesired, 1},
          {"rho3", "rho3", kDesired, 2}, {"rho4", "rho4", kDesired, 3}}},
        {"lyapunov.png", "Lyapunov function V and the residual of V(t) = V(0) - int W (log scale)", "V [J]",
         {{"V", "V", kMeasured, 0}, {"|V - (V(0) - int W)|: quadrature error", "V_residual", kMeasured, 3}}, "t [s]", true},
    };
    // The estimates and the Lyapunov function belong to the adaptive law.
    if (!own) v.plots.resize(1);
    return v;
  }

 private:
  // A diverged run is graded on its rows up to the divergence (no reruns: they diverge too).
  static std::string divergedAt(const Run& run) {
    return " (the run diverged at t = " + core::shortNumber(run.last().t()) + " s: its rows up to there)";
  }
  // The adaptive law's check a diverged run can still answer: whether V stayed non-increasing.
  void divergedLyapunov(const Run& run, Report& r) const {
    const std::string upto = divergedAt(run);
    const auto V = run.series("V");
    double max_increase = 0;
    for (size_t k = 0; k + 1 < V.size(); ++k) {
      if (std::isfinite(V[k + 1] - V[k])) max_increase = std::max(max_increase, V[k + 1] - V[k]);
    }
    r.value("lyapunov_max_increase", max_increase);
    r.check("lyapunov_max_increase", 0.0, max_increase, 1e-9 * (1 + V.front()),
            "V = 1/2 s^T M s + e^T KP e + 1/2 rho~^T Gamma^-1 rho~ (true M with payload, hand-derived) never increases "
            "under the Slotine-Li law: V' = -W <= 0 (seed 003 eqs. (51)-(52)); a rising V means the adaptation law "
            "rho_hat' = Gamma Y^T s is not the one the proof needs" + upto);
  }

  // Tracking converges, from the plant alone: the error over the last tenth of the run against the
  // first tenth's.
  void trackingCheck(const Run& run, Report& r, const std::string& note = "") const {
    const auto t = run.series("t"), e1 = run.series("err_q1"), e2 = run.series("err_q2");
    double early = 0, late = 0;
    for (size_t k = 0; k < t.size(); ++k) {
      const double e = std::max(std::abs(e1[k]), std::abs(e2[k]));
      if (t[k] <= 0.1 * t.back()) early = std::max(early, e);
      if (t[k] >= 0.9 * t.back()) late = std::max(late, e);
    }
    r.value("tracking_error_reduction", late / early);
    r.check("tracking_converges", 0.0, late, 1e-2 * early,
            "e = q_d - q -> 0 (Barbalat, seed 003 ex. 3; q from the plant, q_d from the task's reference): max |e| over "
            "the last tenth of the run within 1% of the first tenth's" + note);
  }
  // q_d(t) - q of dof i at every logged row.
  std::vector<double> trackingError(const Run& run, int i) const {
    const auto t = run.series("t"), q = run.series(i == 0 ? "q1" : "q2");
    std::vector<double> e(t.size());
    Eigen::VectorXd qd(2), vd(2), ad(2);
    for (size_t k = 0; k < t.size(); ++k) {
      reference_->evaluate(t[k], qd, vd, ad);
      e[k] = qd[i] - q[k];
    }
    return e;
  }
  // V at every row, from the logged state, the controller's published e, s and estimates, and
  // the true model (hand-derived closed form with the payload).
  std::vector<double> lyapunov(const Run& run) const {
    const auto q1 = run.series("q1"), q2 = run.series("q2"), e1 = run.series("e_q1"), e2 = run.series("e_q2"),
               s1 = run.series("s_q1"), s2 = run.series("s_q2");
    std::vector<std::vector<double>> rh;
    for (int k = 1; k <= 4; ++k) rh.push_back(run.series("rho" + std::to_string(k) + "_hat"));
    std::vector<double> V(q1.size());
    for (size_t k = 0; k < V.size(); ++k) {
      const Vector2d s(s1[k], s2[k]), e(e1[k], e2[k]);
      const Vector4d rt = rho_ - Vector4d(rh[0][k], rh[1][k], rh[2][k], rh[3][k]);
      V[k] = 0.5 * s.dot(pr::inertia(truth_, Vector2d(q1[k], q2[k])) * s) + e.dot(KP_.cwiseProduct(e)) +
             0.5 * rt.dot(rt.cwiseQuotient(gamma_));
    }
    return V;
  }
  // W = e'^T KD e' + e^T KP KD^-1 KP e with e' = s - Lambda e.
  std::vector<double> dissipation(const Run& run) const {
    const auto e1 = run.series("e_q1"), e2 = run.series("e_q2"), s1 = run.series("s_q1"), s2 = run.series("s_q2");
    const Vector2d lambda = KP_.cwiseQuotient(KD_);
    std::vector<double> W(e1.size());
    for (size_t k = 0; k < W.size(); ++k) {
      const Vector2d e(e1[k], e2[k]), ed = Vector2d(s1[k], s2[k]) - lambda.cwiseProduct(e);
      W[k] = ed.dot(KD_.cwiseProduct(ed)) + e.dot(KP_.cwiseProduct(lambda.cwiseProduct(e)));
    }
    return W;
  }
  // V(0) - int_0^t W at every row, the integral by Simpson's rule (a parabola through three rows
  // for the odd ones), so that its own error stays far below the simulation's.
  std::vector<double> lyapunovIdentity(const Run& run) const {
    const auto V = lyapunov(run);
    const auto Q = runningIntegral(dissipation(run), run.settings().dt_s);
    std::vector<double> out(V.size());
    for (size_t k = 0; k < V.size(); ++k) out[k] = V.front() - Q[k];
    return out;
  }
  static std::vector<double> runningIntegral(const std::vector<double>& f, double h) {
    std::vector<double> Q(f.size(), 0.0);
    for (size_t k = 1; k < f.size(); ++k) {
      if (k % 2 == 0) {
        Q[k] = Q[k - 2] + h / 3 * (f[k - 2] + 4 * f[k - 1] + f[k]);
      } else if (k + 1 < f.size()) {
        Q[k] = Q[k - 1] + h / 12 * (5 * f[k - 1] + 8 * f[k] - f[k + 1]);
      } else {
        Q[k] = Q[k - 1] + h / 12 * (-f[k - 2] + 8 * f[k - 1] + 5 * f[k]);
      }
    }
    return Q;
  }
  // Richardson estimate of that quadrature's error: Simpson on every row against every other row.
  double quadratureError(const Run& run) const {
    const auto W = dissipation(run);
    std::vector<double> coarse;
    for (size_t k = 0; k < W.size(); k += 2) coarse.push_back(W[k]);
    const auto fine = runningIntegral(W, run.settings().dt_s);
    const auto rough = runningIntegral(coarse, 2 * run.settings().dt_s);
    double err = 0;
    for (size_t k = 0; k < rough.size(); ++k) err = std::max(err, std::abs(fine[2 * k] - rough[k]) / 15);
    return err;
  }

  VectorXd KP_, KD_, gamma_;
  pr::Params truth_;
  Vector4d rho_;
  double a2_ = 0;
  bool rich_ = true;
  std::shared_ptr<const core::Reference> reference_;
};

class Polar2rAdaptive final : public Scenario {
 public:
  ScenarioInfo info() const override {
    ScenarioInfo i{"polar2r_adaptive", "003 ex. 3", "polar 2R + unknown payload", "models/polar2r_payload.xml",
                   "models/polar2r.xml",
                   "Polar 2R robot (seed 003 ex. 3) with an unknown payload at the tip, tracking q_d(t) under Slotine-Li\n"
                   "adaptive control: tau = M0 q''_r + C0 q'_r + g0 + Y rho_hat + KD s, rho_hat' = Gamma Y^T s, with the\n"
                   "minimal payload regressor (4 coefficients). The known part comes from the model without payload.\n"
                   "excitation=single: one sinusoid on joint 1, joint 2 held: tracking converges, estimates need not.\n"
                   "Any torque controller can be graded on it (--controller computed_torque): tracking is checked from the\n"
                   "plant; the Lyapunov function and the estimates belong to the adaptive law.",
                   30.0, 1e-3, {0, 0}, {0, 0}};
    i.grades_any_controller = true;
    return i;
  }

  // The unknown payload (plant only), the Slotine-Li gains, the initial estimates and the excitation.
  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("m_p", 2, "kg", "payload mass (plant only: unknown to the controller)").positive(),
        ParamSpec::vector("I_p", {0.01, 0.02, 0.03}, "kg m^2", "payload barycentric inertia, DH frame-2 axes (plant only)")
            .positive(),
        ParamSpec::vector("KP", {100, 100}, "N m/rad", "diagonal proportional gain").positive(),
        ParamSpec::vector("KD", {20, 20}, "N m s/rad", "diagonal derivative gain").positive(),
        ParamSpec::vector("Gamma", {10, 10, 10, 10}, "", "diagonal adaptation gain (rho1..rho4)").positive(),
        ParamSpec::vector("rho0", {0, 0, 0, 0}, "", "initial estimate of rho"),
        ParamSpec::choice("excitation", "rich", {"rich", "single"},
                          "q_d(t): two sinusoids per joint, or one sinusoid on joint 1 with joint 2 held"),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::bodyMass("m_p", "payload").plantOnly(), Binding::bodyInertia("I_p", "payload").plantOnly()};
  }

  Plan plan(const Setup& s) const override { return planWith<Polar2rAdaptiveAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makePolar2rAdaptive() { return std::make_unique<Polar2rAdaptive>(); }

}  // namespace robosim::scenarios
