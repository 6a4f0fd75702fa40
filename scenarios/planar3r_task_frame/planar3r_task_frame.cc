// Scenario planar3r_task_frame (seed 002 ex. 3): the planar 3R tracks a linear path with a quintic
// timing law under kinematic control in the path's frame, q̇ = J# (ṗ_d + R K R^T e): the tangent
// and normal errors decay as e(0) exp(-k t), decoupled, with k_t from "||e|| reduced to one tenth
// within T/2" and k_n = 3 k_t. Trial 1 starts at a matched start found by Newton's method from q0,
// where the error stays zero; trial 2 at a start off the path in both task directions (the matched
// start turned by (0.3, -0.3, 0.2) rad), trial 3 at the exercise's q0 (an offset start).
#include <cmath>
#include <cstdio>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "scenarios/catalog.h"
#include "scenarios/planar_task_error.h"
#include "scenarios/reference/planar_chain.h"

namespace robosim::scenarios {
namespace {

namespace chain = reference::planar_chain;
using Eigen::Matrix2d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class Planar3rTaskFrameAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const Planar3rTaskFrameAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}, {"q3", mjJNT_HINGE}});
    s.requirePlane(Eigen::Vector3d::UnitZ(), "the horizontal x-y plane", PlaneGravity::kNormalOrOff);
    const ParamSet& p = s.params;
    l_ = VectorXd::Constant(3, p.number("l"));
    Pi_ = p.vector("Pi"), Pf_ = p.vector("Pf"), T_ = p.number("T"), q0_ = p.vector("q0");
    reduction_ = p.number("reduction");
    const double reduction = reduction_, ratio = p.number("k_ratio");
    if (!(reduction > 1)) throw ParamError("reduction must be > 1 (the error norm must shrink), got " + core::shortNumber(reduction));
    if (!(ratio >= 1)) throw ParamError("k_ratio must be >= 1 (k_n >= k_t), got " + core::shortNumber(ratio));
    const double len = (Pf_ - Pi_).norm();
    if (!(len > 0)) throw ParamError("Pi and Pf coincide: the path has zero length");
    // With k_n >= k_t, ||e(t)|| <= exp(-k_t t) ||e(0)||, equal for a purely tangential e(0):
    // exp(-k_t T/2) = 1/reduction is the smallest gain meeting the requirement for every start.
    k_t_ = std::log(reduction) / (T_ / 2);
    k_n_ = ratio * k_t_;
    const Vector2d t = (Pf_ - Pi_) / len;
    R_ << t[0], -t[1], t[1], t[0];
    // The matched start: Newton from q0 (then from a few other guesses).
    std::optional<VectorXd> q_m;
    for (const Vector3d& guess : {Vector3d(q0_), Vector3d(0.3, 0.6, 0.9), Vector3d(-0.5, 1.0, 1.0), Vector3d(1.0, -1.0, -1.0)}) {
      if ((q_m = chain::inverseNewton(l_, Pi_, guess))) break;
    }
    if (!q_m) throw ParamError("Pi is out of reach of the 3R (|Pi| must be <= 3 l): no matched start exists");
    if (!(Pf_.norm() < 3 * l_[0])) throw ParamError("Pf is out of reach of the 3R (|Pf| must be < 3 l)");
    q_matched_ = *q_m;
    for (double& v : q_matched_) v = std::remainder(v, 2 * M_PI);
    // Trial 2: the exercise's q0 starts with a purely normal error (e_t(0) = 0); this start has both.
    q_mixed_ = q_matched_ + Vector3d(0.3, -0.3, 0.2);
    e0_ = R_.transpose() * (Pi_ - chain::position(l_, q0_));
    e0_mixed_ = R_.transpose() * (Pi_ - chain::position(l_, q_mixed_));

    Plan plan;
    plan.task.command = core::CommandKind::kJointVelocity;
    core::PointTask& task = plan.task.point.emplace();
    task.axes = {0, 1};
    task.reference = std::make_shared<core::LinearPath>(Pi_, Pf_, std::make_shared<core::Quintic>(len, T_));
    task.task_frame = std::make_shared<core::ConstantTaskFrame>(R_);
    task.axis_names = {"t", "n"};
    plan.controller = {"kinematic_task_frame"};
    plan.controller.set("k", Vector2d(k_t_, k_n_));
    plan.trials = 3;
    plan.starts = {{q_matched_, p.vector("qd0")}, {q_mixed_, p.vector("qd0")}, {q0_, p.vector("qd0")}};
    plan.traced = {"ee"};
    // What the checks and pictures read comes from the plant's end effector and the exercise's path
    // alone (never from what a controller publishes): p_d(t), and the error R^T (p_d - p) in the
    // path's frame, so any controller can run on the exercise and be graded.
    const auto error = [self](int axis) { return [self, axis](const Run& r) { return taskErrorSeries(r, self->task_, axis); }; };
    plan.derived = {closedFormColumn("ref_x", "m", [self](double t, int) { return self->pd(t)[0]; }),
                    closedFormColumn("ref_y", "m", [self](double t, int) { return self->pd(t)[1]; }),
                    {"err_t", "m", error(0)},
                    {"err_n", "m", error(1)},
                    closedFormColumn("e_t_cf", "m", [self](double t, int trial) { return self->expected(t, trial)[0]; }),
                    closedFormColumn("e_n_cf", "m", [self](double t, int trial) { return self->expected(t, trial)[1]; })};
    // The assessment's own helper: `this` is the assessment, which owns it (columns reach it through self).
    task_ = {"ee", [this](double t) { return pd(t); }, [this](double) { return R_; }};
    plan.reads = {"u_q1", "u_q2", "u_q3", "ee_x", "ee_y"};  // the commands, the plant's end effector
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    r.value("k_t", k_t_);
    r.value("k_n", k_n_);
    r.value("R", VectorXd(Eigen::Map<const VectorXd>(R_.data(), 4)));
    r.value("e0_task", e0_);
    r.value("e0_task_mixed", e0_mixed_);
    // q̇(0) of trial 3 (the exercise's offset start) from the hand-written Jacobian: J#(q0) (ṗ_d(0) + R K R^T e(0)), ṗ_d(0) = 0.
    const Vector3d qd0 = run.first(2).get({"u_q1", "u_q2", "u_q3"});
    const Vector3d qd0_cf = chain::pseudoInverse(chain::jacobian(l_, q0_)) * (R_ * Vector2d(k_t_, k_n_).asDiagonal() * e0_);
    r.value("qd0", qd0);
    r.check("qd0", qd0_cf, qd0, 1e-9 * (1 + qd0_cf.norm()),
            "J#(q0) R K R^T (Pi - f(q0)) with J, f of the planar 3R written by hand (J# = J^T (J J^T)^-1)");

    const double half = T_ / 2;
    if (!(e0_.norm() > 1e-12)) {
      r.value("err_ratio_half", nullptr);
      r.notApplicable("err_ratio_half", "q0 is itself a matched start: there is no initial error to reduce");
      r.notApplicable("err_ratio_half_bound", "q0 is itself a matched start");
    } else if (const auto row = run.at(half, 2)) {
      const auto ratio = [this, half](const Run& x) {
        return VectorXd::Constant(1, taskError(*x.at(half, 2), task_).norm() / taskError(x.first(2), task_).norm());
      };
      const double ratio_cf = expected(row->t(), 2).norm() / e0_.norm();
      r.value("err_ratio_half", ratio(run)[0]);
      r.compareIdealVelocity(run, "err_ratio_half", VectorXd::Constant(1, ratio_cf), ratio, 1e-9,
                "sqrt(e_t(0)^2 exp(-2 k_t T/2) + e_n(0)^2 exp(-2 k_n T/2)) / ||e(0)|| (<= 1/reduction by design)");
      r.check("err_ratio_half_bound", 0.0, std::max(0.0, ratio(run)[0] - 1 / reduction_), 1e-9,
              "requirement 4: ||e(T/2)|| / ||e(0)|| <= 1/reduction (check value: the excess, 0 when met)");
    } else {
      r.value("err_ratio_half", nullptr);
      r.skip("err_ratio_half", "the run ends before T/2");
      r.skip("err_ratio_half_bound", "the run ends before T/2");
    }
    r.compareIdealVelocity(run, "task_error_history", VectorXd::Zero(1), [this](const Run& x) {
      return VectorXd::Constant(1, std::max(maxTaskErrorDeviation(x, 1, task_, [this](double t) { return expected(t, 1); }),
                                            maxTaskErrorDeviation(x, 2, task_, [this](double t) { return expected(t, 2); })));
    }, 1e-9, "max over trials 2 and 3 of |R^T (p_d - p) - diag(exp(-k_t t), exp(-k_n t)) e_R(0)| per axis (p: the "
             "plant's site, p_d: the quintic path)",
       std::max(e0_.norm(), e0_mixed_.norm()));  // the errors they start from

    r.value("q0_matched", q_matched_);
    const auto matched = [this](const Run& x) { return VectorXd::Constant(1, maxTrackingError(x, 0, task_)); };
    r.value("max_err_matched", matched(run)[0]);
    r.compareIdealVelocity(run, "max_err_matched", VectorXd::Zero(1), matched, 1e-9,
              "e(0) = 0 at the matched start (Newton on the hand-written f), so e(t) = 0 for all t", (Pf_ - Pi_).norm());
  }

  Visuals visuals(const Run& run) const override {
    Visuals v;
    v.lines = {{{Vector3d(Pi_[0], Pi_[1], 0), Vector3d(Pf_[0], Pf_[1], 0)}}};
    v.trace = "ee";
    v.marker_columns = {"ref_x", "ref_y", ""};
    v.hud = {{"e_t [m]", "err_t"}, {"e_n [m]", "err_n"}};
    v.frame_points = {Vector3d(Pi_[0], Pi_[1], 0), Vector3d(Pf_[0], Pf_[1], 0), Vector3d::Zero()};
    v.view = View::kTopDown;
    v.plots = {
        {"task_error.png", "Task-frame errors from the offset start q0 (trial 3)", "error [m]",
         {trialSeries(run, "e_t", "err_t", kMeasured, 0), trialSeries(run, "e_n", "err_n", kMeasured, 1),
          trialSeries(run, "e_t closed form", "e_t_cf", kClosedForm, 0),
          trialSeries(run, "e_n closed form", "e_n_cf", kClosedForm, 1)}},
        {"mixed_error.png", "Task-frame errors from a start with both components (trial 2)", "error [m]",
         {trialSeries(run, "e_t", "err_t", kMeasured, 0, 1), trialSeries(run, "e_n", "err_n", kMeasured, 1, 1),
          trialSeries(run, "e_t closed form", "e_t_cf", kClosedForm, 0, 1),
          trialSeries(run, "e_n closed form", "e_n_cf", kClosedForm, 1, 1)}},
        {"matched_error.png", "Task-frame errors from the matched start (trial 1)", "error [m]",
         {trialSeries(run, "e_t", "err_t", kMeasured, 0, 0), trialSeries(run, "e_n", "err_n", kMeasured, 1, 0)}},
        {"joint_velocity.png", "Joint velocity commands from the offset start (trial 3)", "q' [rad/s]",
         {trialSeries(run, "q1'", "u_q1", kMeasured, 0), trialSeries(run, "q2'", "u_q2", kMeasured, 1),
          trialSeries(run, "q3'", "u_q3", kMeasured, 2)}},
        {"position.png", "End-effector position and the path (trial 3)", "position [m]",
         {trialSeries(run, "p_x", "ee_x", kMeasured, 0), trialSeries(run, "p_y", "ee_y", kMeasured, 1),
          trialSeries(run, "p_d,x", "ref_x", kDesired, 0), trialSeries(run, "p_d,y", "ref_y", kDesired, 1)}},
    };
    return v;
  }

 private:
  // The exercise's own path, eq. (2): p_d = Pi + s(t) (Pf - Pi), s = 6 tau^5 - 15 tau^4 + 10 tau^3.
  Vector2d pd(double t) const {
    const double tau = std::clamp(t / T_, 0.0, 1.0);
    return Pi_ + tau * tau * tau * (10 - 15 * tau + 6 * tau * tau) * (Pf_ - Pi_);
  }
  // e_R(t) = diag(exp(-k_t t), exp(-k_n t)) e_R(0); zero from the matched start.
  Vector2d expected(double t, int trial) const {
    if (trial == 0) return Vector2d::Zero();
    const Vector2d& e0 = trial == 1 ? e0_mixed_ : e0_;
    return Vector2d(e0[0] * std::exp(-k_t_ * t), e0[1] * std::exp(-k_n_ * t));
  }

  VectorXd l_, q0_, q_matched_, q_mixed_;
  Vector2d Pi_, Pf_, e0_, e0_mixed_;
  double T_ = 1, k_t_ = 0, k_n_ = 0, reduction_ = 10;
  Matrix2d R_;
  PlanarTask task_;
};

class Planar3rTaskFrame final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"planar3r_task_frame", "002 ex. 3", "3R planar, equal links, horizontal plane", "models/planar3r.xml", "plant",
            "Planar 3R tracking a linear rest-to-rest path (quintic timing) by joint velocities\n"
            "q' = J# (pd' + R K R^T e) in the path frame: e_t, e_n decay as exp(-k_t t), exp(-k_n t) with\n"
            "k_t = ln(reduction) / (T/2) and k_n = k_ratio k_t. Trials: a matched start, a start with tangential\n"
            "and normal errors, and q0.",
            4.0, 1e-3, {-M_PI / 2, 0, M_PI / 2}, {0, 0, 0}, true, 1, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("l", 2, "m", "length of each link").positive(),
        ParamSpec::vector("Pi", {4, 2}, "m", "path start point"),
        ParamSpec::vector("Pf", {-2, 4}, "m", "path end point"),
        ParamSpec::number("T", 4, "s", "motion time").positive(),
        ParamSpec::number("reduction", 10, "", "||e|| must fall to 1/reduction of ||e(0)|| within T/2 (> 1)"),
        ParamSpec::number("k_ratio", 3, "", "k_n / k_t: the normal error decays this many times faster (>= 1)"),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::planarLinkLength("l", 1), Binding::planarLinkLength("l", 2), Binding::planarLinkLength("l", 3)};
  }

  Plan plan(const Setup& s) const override { return planWith<Planar3rTaskFrameAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makePlanar3rTaskFrame() { return std::make_unique<Planar3rTaskFrame>(); }

}  // namespace robosim::scenarios
