// Scenario mass_pulley_pid (seed 000 ex. 3, PID part): a mass B on a table, tied by a rigid cable
// over a pulley to a hanging mass M, regulated to theta_d by a PID whose integral is controller
// state. The Routh margin KP - (B + M) KI / KD decides stability; the simulation decides it again
// from the growth of its own error envelope, and its trajectory is checked against the
// closed-form response of the linear closed loop.
#include <cmath>

#include "core/joint_references.h"
#include "scenarios/catalog.h"
#include "scenarios/envelope.h"
#include "scenarios/modes.h"
#include "scenarios/mass_pulley_common.h"
#include "scenarios/reference/linear_system.h"
#include "scenarios/reference/mass_pulley.h"

namespace robosim::scenarios {
namespace {

namespace mp = reference::mass_pulley;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class MassPulleyPidAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const MassPulleyPidAssessment>& self, const Setup& s) {
    s.requireJoints({{"theta", mjJNT_SLIDE}, {"drop", mjJNT_SLIDE}});
    const ParamSet& p = s.params;
    plant_ = {p.number("B"), p.number("M"), p.number("g0"), 0};
    KP_ = p.number("KP");
    KD_ = p.number("KD");
    KI_ = p.number("KI");
    theta_d_ = p.number("theta_d");
    duration_ = s.duration_s;
    const VectorXd q0 = p.vector("q0"), qd0 = p.vector("qd0");
    if (q0[1] != q0[0] || qd0[1] != qd0[0]) throw ParamError("the rigid cable needs drop = theta: q0 and qd0 must have equal entries");
    x0_ = Eigen::Vector3d(q0[0], qd0[0], 0);
    loop_ = mp::pidRigid(plant_, KP_, KD_, KI_, theta_d_);

    Plan plan;
    plan.task.joints = {"theta"};
    plan.task.joint_reference = std::make_shared<core::ConstantReference>(VectorXd::Constant(1, theta_d_));
    plan.controller = {"pid"};
    plan.controller.set("kp", KP_).set("kd", KD_).set("ki", KI_);
    plan.actuated_joints = {"theta"};
    plan.traced = {"B", "M"};
    plan.derived = {{"theta_cf", "m", [self](const Run& r) { return self->closedFormTheta(r); }},
                    // Derived columns are added in order: theta_cf is in the log by now.
                    {"e_cf", "m", [self](const Run& r) {
                       auto e = r.series("theta_cf");
                       for (double& x : e) x = self->theta_d_ - x;
                       return e;
                     }},
                    closedFormColumn("gravity_load", "N", [self](double, int) { return -self->plant_.M * self->plant_.g0; }),
                    // The error theta_d - theta of the plant (what the checks read, whichever law runs).
                    {"theta_error", "m", [self](const Run& r) {
                       auto e = r.series("theta");
                       for (double& x : e) x = self->theta_d_ - x;
                       return e;
                     }}};
    // The columns the checks read, as typed handles resolved before the first step; the pictures'.
    theta_ = plan.read("theta");
    theta_dot_ = plan.read("theta_dot");
    force_ = plan.read("u_theta");
    theta_error_ = plan.read("theta_error");
    for (const char* c : {"theta_cf", "e_cf", "gravity_load"}) plan.read(c);
    plan.own_law_reads = {{"u_i_theta", "the PID's integral action KI z on theta [N], shown when the PID runs"}};
    plan.own_law_checks = {"stable", "envelope_rate", "poles", "theta_max_dev", "F_final", "theta_to_theta_d",
                           "integral_force_to_gravity"};
    return plan;
  }

  // A run that diverged is unstable for all to see: its values and the stability check still count.
  bool evaluatesFailedRuns() const override { return true; }

  // The loop's stability, from the gains (Routh, the characteristic roots) and from the simulation
  // alone: the error envelope over the second half of the run shrinks (growth rate below -1e-3 1/s;
  // a constant error is not asymptotic stability).
  struct Stability {
    double margin = 0;
    Eigen::VectorXcd poles;
    double rate = 0;
    bool stable = false;
  };
  Stability stability(const Run& run) const {
    Stability s;
    s.margin = mp::routhMargin(plant_, KP_, KD_, KI_);
    s.poles = reference::polynomialRoots(mp::pidCharacteristic(plant_, KP_, KD_, KI_));
    s.rate = envelopeRate(run.series("t"), run.series(theta_error_), run.last().t() / 2);
    s.stable = s.rate < -1e-3;
    return s;
  }

  // KI z of the PID from the plant's state and the force it received: F - KP e + KD theta'.
  double integralAction(const Row& x) const { return x[force_] - KP_ * (theta_d_ - x[theta_]) + KD_ * x[theta_dot_]; }

  // The values of any law's run.
  void evaluate(const Run& run, Report& r) const override {
    const Row end = run.last();
    const Stability st = stability(run);
    r.value("theta_final", end[theta_]);
    r.value("F_final", end[force_]);
    r.value("F_integral_final", nullptr);  // the PID's own (evaluateOwnLaw)
    r.value("routh_margin", st.margin);
    r.value("poles", interleaved(st.poles));
    r.value("stable", st.stable);
    r.value("envelope_rate", st.rate);
  }

  // Another law: graded on the task alone.
  void evaluateAnotherLaw(const Run& run, Report& r) const override { lawIndependentChecks(run, r); }

  // The exercise's PID with its gains KP, KD, KI: its closed form, poles and steady state.
  void evaluateOwnLaw(const Run& run, Report& r) const override {
    const Row end = run.last();
    const double t_end = end.t();
    const Stability st = stability(run);
    const double margin = st.margin;
    const Eigen::VectorXcd& poles = st.poles;
    const double rate = st.rate;
    const bool stable = st.stable;
    r.value("F_integral_final", integralAction(end));
    // A stable loop shows it in the envelope once its slowest mode has decayed by e over the run's
    // second half; a shorter run cannot tell (its envelope may still grow while the modes mix).
    double slowest = INFINITY;  // the smallest decay rate |Re p| [1/s]
    for (int i = 0; i < poles.size(); ++i) slowest = std::min(slowest, -poles[i].real());
    const bool routh_stable = margin > 0 && KI_ > 0;
    if (routh_stable && run.completed() && slowest * t_end / 2 < 1) {
      const double needed_s = std::ceil(2 / slowest);
      char why[240];
      std::snprintf(why, sizeof(why),
                    "the run is too short to see the slowest mode (decay rate %.3g 1/s) decay by e over its second half: "
                    "it needs about %.0f s (--duration %.0f)",
                    slowest, needed_s, needed_s);
      r.skip("stable", why);
    } else {
      r.check("stable", routh_stable ? 1.0 : 0.0, stable ? 1.0 : 0.0, 0,
              "Routh criterion on (B + M) s^3 + KD s^2 + KP s + KI (KD, KI > 0, KP - (B + M) KI / KD > 0; 1 = stable) vs "
              "the simulated error envelope (growth rate of max |e| over the second half < -1e-3 1/s)");
    }
    if (!run.completed()) {
      r.note("the run diverged at t = " + core::shortNumber(t_end) + " s: only the stability verdict is checked");
      return;
    }
    // envelope_rate: the slope of ln max |e| over 8 windows of the run's second half [1/s]. When one
    // real pole dominates there (the others' modes decayed by e^-10 relative to it by t_end / 2), it
    // is that pole's real part; an oscillatory dominant mode is sampled by windows shorter than its
    // period, which biases the slope.
    {
      int dom = 0;
      for (int i = 1; i < poles.size(); ++i) {
        if (poles[i].real() > poles[dom].real()) dom = i;
      }
      double gap = INFINITY;  // how much faster the next mode decays [1/s]
      for (int i = 0; i < poles.size(); ++i) {
        if (i != dom) gap = std::min(gap, poles[dom].real() - poles[i].real());
      }
      const bool real_dominant = std::abs(poles[dom].imag()) <= 1e-9 * (1 + std::abs(poles[dom]));
      const bool held = run.settings().timing == sim::ControlTiming::kSampled &&
                        run.settings().control_period_s > run.settings().dt_s * (1 + 1e-9);
      if (held) {
        r.notApplicable("envelope_rate", "the force is held over the control period: a sampled-data loop, whose modes are "
                                         "not the continuous characteristic polynomial's roots");
      } else if (!real_dominant) {
        r.notApplicable("envelope_rate", "the dominant poles are a complex pair: windows shorter than their period sample "
                                         "the envelope unevenly");
      } else if (!(gap * t_end / 2 >= 10)) {
        r.notApplicable("envelope_rate", "the next mode has not decayed by e^-10 relative to the dominant one by t_end / 2 "
                                         "(a longer run)");
      } else {
        r.check("envelope_rate", poles[dom].real(), rate, 1e-3 * std::abs(poles[dom].real()) + 1e-9,
                "the dominant (real) root of (B + M) s^3 + KD s^2 + KP s + KI vs the slope of ln max |e| over 8 windows of "
                "the run's second half; tolerance 1e-3 of it (the faster modes' remainder)");
      }
    }

    // The loop's poles identified from the logged error (Prony, order 3; the gains are not used).
    const auto identified = [this, &poles](const Run& x) {
      const auto e = x.series(theta_error_);
      const size_t stride = std::max<size_t>(1, std::lround(0.05 / x.settings().dt_s));
      std::vector<double> y;
      for (size_t k = 0; k < e.size(); k += stride) y.push_back(e[k]);
      return interleaved(matchRoots(poles, identifyModes(y, stride * x.settings().dt_s, 3)));
    };
    const size_t samples = run.series("t").size() / std::max<long>(1, std::lround(0.05 / run.settings().dt_s));
    if (samples >= 12) {
      r.value("poles_identified", identified(run));
      r.compare(run, "poles", interleaved(poles), identified, 1e-5 * (1 + poles.cwiseAbs().maxCoeff()),
                "roots of the characteristic polynomial (B + M) s^3 + KD s^2 + KP s + KI vs the modes identified from "
                "the logged error (Prony's method, samples every 50 ms)");
    } else {
      r.value("poles_identified", nullptr);
      r.skip("poles", "the run is too short to identify three modes from samples every 50 ms (needs 0.6 s)");
    }

    // The whole motion against the closed-form response of the linear loop. The rigid cable is a
    // stiff but soft equality: the ideal rigid motion holds to the order of the cable's own violation.
    const RigidCableTolerance cable = rigidCableTolerance(run);
    const auto deviation = [this](const Run& x) {
      double dev = 0;
      const auto th = x.series(theta_), th_cf = closedFormTheta(x);
      for (size_t k = 0; k < th.size(); ++k) dev = std::max(dev, std::abs(th[k] - th_cf[k]));
      return VectorXd::Constant(1, dev);
    };
    r.value("theta_max_dev", deviation(run)[0]);
    r.compare(run, "theta_max_dev", VectorXd::Zero(1), deviation, cable.tol + 1e-12,
              "max over the run of |theta - closed-form theta(t)| (matrix exponential of the linear loop); " + cable.how,
              std::abs(theta_d_ - x0_[0]));  // the step the loop makes
    const VectorXd x_cf = closedForm(t_end);  // (theta, theta', z)
    const double F_cf = KP_ * (theta_d_ - x_cf[0]) - KD_ * x_cf[1] + KI_ * x_cf[2];
    const auto final_force = [this](const Run& x) { return VectorXd::Constant(1, x.last()[force_]); };
    r.compare(run, "F_final", VectorXd::Constant(1, F_cf), final_force,
              (KP_ + KD_ + KI_ * t_end) * (cable.tol + 1e-12) + 1e-9 * (1 + std::abs(F_cf)),
              "the PID law on the closed-form state at the end; the cable tolerance carried through the gains");

    // Steady state, where the closed form says the run has settled (to 1e-3 of the step it takes).
    const double residual = std::abs(x_cf[0] - theta_d_), step = std::max(std::abs(theta_d_ - x0_[0]), 1e-3);
    if (!(margin > 0 && KI_ > 0)) {
      const std::string why = KI_ > 0 ? "the gains violate the Routh condition: no steady state"
                                      : "KI = 0: no integral action to balance gravity";
      r.notApplicable("theta_to_theta_d", why);
      r.notApplicable("integral_force_to_gravity", why);
    } else if (residual > 1e-3 * step) {
      // How long it would take: the slowest pole's decay e^(Re p t) from what is left at the end.
      const double needed_s = std::ceil(t_end + std::log(residual / (1e-3 * step)) / slowest);
      char why[240];
      std::snprintf(why, sizeof(why),
                    "the run ends before settling: the closed form is still %.3g m from theta_d; it settles to 1e-3 of "
                    "the step in about %.0f s (--duration %.0f)",
                    residual, needed_s, needed_s);
      r.skip("theta_to_theta_d", why);
      r.skip("integral_force_to_gravity", why);
    } else {
      r.value("theta_steady", theta_d_);
      const auto final_theta = [this](const Run& x) { return VectorXd::Constant(1, x.last()[theta_]); };
      r.compare(run, "theta_to_theta_d", VectorXd::Constant(1, theta_d_), final_theta, residual + cable.tol + 1e-12,
                "the closed-form steady state theta_d; tolerance: the closed form's transient left at the end (under 1e-3 "
                "of the step) and the cable's");
      const auto integral_force = [this](const Run& x) { return VectorXd::Constant(1, integralAction(x.last())); };
      r.compare(run, "integral_force_to_gravity", VectorXd::Constant(1, -plant_.M * plant_.g0), integral_force,
                std::abs(KI_ * x_cf[2] + plant_.M * plant_.g0) + KI_ * t_end * (cable.tol + 1e-12),
                "the closed-form steady state KI z = -M g0 (the integral balances gravity); tolerance: the closed form's "
                "transient left at the end and the cable's");
    }
    noteCableTension(run, r);
  }

  // What the exercise asks of any law, from the plant alone: theta reaches theta_d, and at rest the
  // force on B balances the hanging mass's weight (M g0 through the cable), to 1e-3 of each.
  void lawIndependentChecks(const Run& run, Report& r) const {
    // A run that diverged is graded on its last finite state (it fails), not left without checks; the
    // cable's violation there says nothing about a rigid cable, so no allowance for it.
    RigidCableTolerance cable{0, "a diverged run: no cable allowance"};
    if (run.completed()) cable = rigidCableTolerance(run);
    else r.note("the run diverged at t = " + core::shortNumber(run.last().t()) + " s");
    const double step = std::max(std::abs(theta_d_ - x0_[0]), 1e-3), weight = plant_.M * plant_.g0;
    r.check("theta_reaches_theta_d", theta_d_, run.last()[theta_], 1e-3 * step + cable.tol + 1e-12,
            "the set point theta_d at the end of the run; tolerance 1e-3 of the step (no closed form of another law's "
            "transient) and the cable's");
    r.check("force_balances_gravity", -weight, run.last()[force_], 1e-3 * std::max(weight, 1e-3) + 1e-9,
            "-M g0: at rest the force on B holds the hanging mass (the exercise's statics); tolerance 1e-3 of M g0");
    noteCableTension(run, r);
  }

  void noteCableTension(const Run& run, Report& r) const {
    const double tension = minCableTension(run, plant_.M, plant_.g0);
    r.value("min_cable_tension", tension);
    if (tension < 0) {
      r.note("the rigid cable pushes the hanging mass (tension down to " + core::shortNumber(tension) +
             " N): the exercise's cable is bilateral; a real one would go slack");
    }
  }

  Visuals visuals(const Run& run) const override {
    // The PID's integral action and closed form belong to the exercise's law; another law's run
    // shows the plant, its force and the set point.
    const bool pid = run.exerciseController();
    std::vector<HudItem> hud = {{"theta [m]", "theta"}, {"F [N]", "u_theta"}};
    if (pid) hud.push_back({"KI z [N]", "u_i_theta"});
    Visuals v = massPulleyScene(theta_d_, hud);
    v.keep_in_view = {"B", "M"};
    PlotRequest theta{"theta.png", "Position of B (seed 000 ex. 3, " + std::string(pid ? "PID" : run.controllerName()) + ")",
                   "theta [m]",
                   {{"theta", "theta", kMeasured, 0}, {"theta_d", "", kDesired, 1, false, {0.0, duration_}, {theta_d_, theta_d_}}}};
    PlotRequest force{"force.png", pid ? "Force on B and its integral part" : "Force on B", "F [N]",
                   {{"F", "u_theta", kMeasured, 0}, {"-M g0", "gravity_load", kDesired, 1}}};
    PlotRequest error{"error.png", "|theta_d - theta| on a log scale: the slowest pole's decay", "|e| [m]",
                   {{"|e|", "theta_error", kMeasured, 0}}, "t [s]", true};
    if (pid) {
      theta.series.insert(theta.series.begin() + 1, {"closed form", "theta_cf", kClosedForm, 2});
      force.series.insert(force.series.begin() + 1, {"KI z", "u_i_theta", kMeasured, 3});
      error.series.push_back({"closed form", "e_cf", kClosedForm, 2});
    }
    v.plots = {theta, force, error};
    return v;
  }

 private:
  VectorXd closedForm(double t) const { return reference::affineResponse(loop_.A, loop_.b, x0_, t); }
  // The closed-form theta at every logged time of a run (one exponential per step, not per row).
  std::vector<double> closedFormTheta(const Run& run) const {
    const Eigen::MatrixXd X = reference::affineResponses(loop_.A, loop_.b, x0_, run.series("t"));
    return std::vector<double>(X.row(0).begin(), X.row(0).end());
  }

  mp::Plant plant_;
  double KP_ = 0, KD_ = 0, KI_ = 0, theta_d_ = 0, duration_ = 0;
  VectorXd x0_;
  mp::LinearLoop loop_;
  // The log columns the checks read (Plan::read: resolved before the first step).
  Column theta_, theta_dot_, force_, theta_error_;
};

class MassPulleyPid final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"mass_pulley_pid", "000 ex. 3", "mass-pulley, rigid cable", "models/mass_pulley_rigid.xml", "plant",
            "Mass B pulled over a pulley by a hanging mass M (rigid cable) under F = KP e - KD theta' + KI z, z' = e:\n"
            "stable iff KD > 0, KI > 0 and KP - (B + M) KI / KD > 0; then theta -> theta_d and KI z -> -M g0.\n"
            "Any torque controller can be graded on it (--controller computed_torque): the checks read the plant; those\n"
            "of the PID's closed form are not applicable to another law.",
            20.0, 1e-3, {0, 0}, {0, 0}, false, 1, /*grades_any_controller=*/true};
  }

  // The exercise's data: the two masses, gravity, the set point and the PID gains.
  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("B", 2, "kg", "driven mass on the table").positive(),
        ParamSpec::number("M", 1, "kg", "hanging mass").positive(),
        ParamSpec::number("g0", 9.81, "m/s^2", "gravity").nonNegative(),
        ParamSpec::number("theta_d", 0.5, "m", "set point of theta"),
        ParamSpec::number("KP", 60, "N/m", "proportional gain"),
        ParamSpec::number("KD", 20, "N s/m", "derivative gain").positive(),
        ParamSpec::number("KI", 30, "N/(m s)", "integral gain").nonNegative(),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::bodyMass("B", "B"), Binding::bodyMass("M", "M"), Binding::gravity("g0")};
  }

  Plan plan(const Setup& s) const override { return planWith<MassPulleyPidAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeMassPulleyPid() { return std::make_unique<MassPulleyPid>(); }

}  // namespace robosim::scenarios
