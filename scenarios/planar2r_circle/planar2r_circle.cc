// Scenario planar2r_circle (seed 004 ex. 3): the planar 2R tracks a circle traced clockwise at
// speed v with kinematic control in the frame moving with the path (x_r tangent, y_r outward):
// q̇ = J^-1 (ṗ_d + (R K R^T - Omega) e), Omega = Ṙ R^T, so that the task-frame errors decay as
// exp(-t/tau_x), exp(-t/tau_y), decoupled. The seed's law (20) has R and R^T swapped and the
// opposite sign of S (docs/seed-errata.md). Trials: matched start elbow up, elbow down, then the
// offset start q0 (the seed's q_off).
#include <cmath>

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
class Planar2rCircleAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const Planar2rCircleAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}});
    s.requirePlane(Eigen::Vector3d::UnitZ(), "the horizontal x-y plane", PlaneGravity::kNormalOrOff);
    const ParamSet& p = s.params;
    l_ = Vector2d(p.number("L1"), p.number("L2"));
    C0_ = p.vector("C0"), R_ = p.number("R"), v_ = p.number("v"), q_off_ = p.vector("q0");
    k_ = Vector2d(1 / p.number("tau_x"), 1 / p.number("tau_y"));
    const Vector2d P0 = C0_ + Vector2d(R_, 0);
    const auto up = chain::inverse2R(l_[0], l_[1], P0, true), down = chain::inverse2R(l_[0], l_[1], P0, false);
    if (!up || !down) {
      throw ParamError("P0 = C0 + (R, 0) is out of reach of the 2R (|P0| must lie in [|L1 - L2|, L1 + L2])");
    }
    q_up_ = *up, q_down_ = *down;
    // Every path point must be reachable away from the boundary, or J^-1 blows up.
    for (double a = 0; a < 2 * M_PI; a += 0.01) {
      const double r = (C0_ + R_ * Vector2d(std::cos(a), std::sin(a))).norm();
      if (!(r < l_.sum() * (1 - 1e-6) && r > std::abs(l_[0] - l_[1]) * (1 + 1e-6) + 1e-9)) {
        throw ParamError("the circle leaves the 2R's reachable annulus (|p| must stay inside (|L1 - L2|, L1 + L2))");
      }
    }
    e0_ = frame(0).transpose() * (P0 - chain::position(l_, q_off_));

    auto circle = std::make_shared<core::CirclePath>(C0_, R_, v_, true);
    Plan plan;
    plan.task.command = core::CommandKind::kJointVelocity;
    core::PointTask& task = plan.task.point.emplace();
    task.axes = {0, 1};
    task.reference = circle;
    task.task_frame = std::make_shared<core::PlanarTangentFrame>(circle);
    task.axis_names = {"rx", "ry"};
    plan.controller = {"kinematic_task_frame"};
    plan.controller.set("k", k_);
    plan.trials = 3;
    const VectorXd qd0 = p.vector("qd0");
    plan.starts = {{q_up_, qd0}, {q_down_, qd0}, {q_off_, qd0}};
    plan.traced = {"ee", "link2"};
    const auto axis = [self](int col, int i) { return [self, col, i](double t, int) { return self->frame(t)(i, col); }; };
    // What the checks and pictures read comes from the plant's end effector and the task's path
    // alone (never from what a controller publishes): p_d(t), and the error R^T (p_d - p) in the
    // frame rotating with the path.
    const auto error = [self](int axis) { return [self, axis](const Run& r) { return taskErrorSeries(r, self->task_, axis); }; };
    plan.derived = {closedFormColumn("ref_x", "m", [self](double t, int) { return self->pd(t)[0]; }),
                    closedFormColumn("ref_y", "m", [self](double t, int) { return self->pd(t)[1]; }),
                    {"err_rx", "m", error(0)},
                    {"err_ry", "m", error(1)},
                    closedFormColumn("e_rx_cf", "m", [self](double t, int trial) { return self->expected(t, trial)[0]; }),
                    closedFormColumn("e_ry_cf", "m", [self](double t, int trial) { return self->expected(t, trial)[1]; }),
                    closedFormColumn("xr_x", "", axis(0, 0)), closedFormColumn("xr_y", "", axis(0, 1)),
                    closedFormColumn("yr_x", "", axis(1, 0)), closedFormColumn("yr_y", "", axis(1, 1))};
    // The assessment's own helper: `this` is the assessment, which owns it (columns reach it through self).
    task_ = {"ee", [this](double t) { return pd(t); }, [this](double t) { return frame(t); }};
    plan.reads = {"u_q1", "u_q2", "ee_x", "ee_y", "ref_x", "ref_y", "err_rx", "err_ry", "e_rx_cf", "e_ry_cf"};
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    const auto J = [this](const Vector2d& q) { return Matrix2d(chain::jacobian(l_, q)); };
    const Vector2d pd0_dot(0, -v_);  // clockwise from C0 + (R, 0): straight down
    r.value("q0_up", q_up_);
    r.value("q0_down", q_down_);
    const std::string ik = "hand-written 2R inverse kinematics, then f(q) of the plant at t = 0 against P0";
    r.check("q0_match", Vector3d(0, 0, 0).head(2), Vector2d(maxStartError(run, 0), maxStartError(run, 1)), 1e-12,
            "|f(q0_up) - P0|, |f(q0_down) - P0| with f of the plant (MuJoCo), q0 from the " + ik);
    const Vector2d qd_up = run.first(0).get({"u_q1", "u_q2"}), qd_down = run.first(1).get({"u_q1", "u_q2"});
    r.value("qd0_up", qd_up);
    r.value("qd0_down", qd_down);
    const Vector2d qd_up_cf = J(q_up_).inverse() * pd0_dot, qd_down_cf = J(q_down_).inverse() * pd0_dot;
    r.check("qd0_up", qd_up_cf, qd_up, 1e-9 * (1 + qd_up_cf.norm()), "J^-1(q0_up) p_d'(0), J of the 2R written by hand");
    r.check("qd0_down", qd_down_cf, qd_down, 1e-9 * (1 + qd_down_cf.norm()), "J^-1(q0_down) p_d'(0), J written by hand");

    // The offset start: q̇(0) = J^-1 (ṗ_d(0) + (R K R^T - Omega) e(0)), Omega = S(-v/R) for clockwise motion.
    const Vector2d e0_world = frame(0) * e0_;
    Matrix2d Omega;
    Omega << 0, v_ / R_, -v_ / R_, 0;
    const Vector2d qd0_cf = J(q_off_).inverse() * (pd0_dot + (frame(0) * k_.asDiagonal() * frame(0).transpose() - Omega) * e0_world);
    const Vector2d qd0 = run.first(2).get({"u_q1", "u_q2"});
    r.value("e0", e0_world);
    r.value("e0_task", e0_);
    r.value("qd0", qd0);
    r.check("qd0", qd0_cf, qd0, 1e-9 * (1 + qd0_cf.norm()),
            "J^-1(q_off) (p_d'(0) + (R K R^T - Omega) e(0)) from the derivation of d/dt (R^T e) = -K R^T e");

    // The decay in the rotating frame, measured: e_R(t)/e_R(0) at t = tau, and the whole history.
    const Vector2d tau(1 / k_[0], 1 / k_[1]);
    const auto ratio = [this, tau](const Run& x) {
      const Vector2d e0 = taskError(x.first(2), task_);
      const auto ax = x.at(tau[0], 2), ay = x.at(tau[1], 2);
      if (!ax || !ay) return Vector2d(NAN, NAN);
      return Vector2d(taskError(*ax, task_)[0] / e0[0], taskError(*ay, task_)[1] / e0[1]);
    };
    if (run.at(tau.maxCoeff(), 2)) {
      const auto at_x = run.at(tau[0], 2), at_y = run.at(tau[1], 2);
      r.value("task_err_ratio", ratio(run));
      r.compareIdealVelocity(run, "task_err_ratio", Vector2d(std::exp(-at_x->t() * k_[0]), std::exp(-at_y->t() * k_[1])),
                             [ratio](const Run& x) { return VectorXd(ratio(x)); }, 1e-9,
                             "e_rx(tau_x)/e_rx(0) = e_ry(tau_y)/e_ry(0) = exp(-1) (at the logged rows nearest tau), "
                             "e_R = R^T (p_d - p) of the plant's site");
    } else {
      r.value("task_err_ratio", nullptr);
      r.skip("task_err_ratio", "the run ends before max(tau_x, tau_y)");
    }
    r.compareIdealVelocity(run, "task_error_history", VectorXd::Zero(1), [this](const Run& x) {
      return VectorXd::Constant(1, maxTaskErrorDeviation(x, 2, task_, [this](double t) { return expected(t, 2); }));
    }, 1e-9, "max over trial 3 of |R^T (p_d - p) - diag(exp(-t/tau_x), exp(-t/tau_y)) e_R(0)| per axis",
       e0_.norm());  // the error it starts from
    const auto matched = [this](const Run& x) {
      return VectorXd::Constant(1, std::max(maxTrackingError(x, 0, task_), maxTrackingError(x, 1, task_)));
    };
    r.value("max_err_matched", matched(run)[0]);
    r.compareIdealVelocity(run, "max_err_matched", VectorXd::Zero(1), matched, 1e-9,
                           "e(0) = 0 from either matched start, so e(t) = 0 for all t (both elbows)", R_);
  }

  Visuals visuals(const Run& run) const override {
    Visuals v;
    Line circle;
    for (int i = 0; i <= 96; ++i) {
      const double a = 2 * M_PI * i / 96;
      circle.points_W.emplace_back(C0_[0] + R_ * std::cos(a), C0_[1] + R_ * std::sin(a), 0);
    }
    circle.width_m = 0.04 * R_;
    v.lines = {circle};
    v.trace = "ee";
    v.marker_columns = {"ref_x", "ref_y", ""};
    // The task frame at the desired point: x_r (tangent) red-orange, y_r (outward normal) blue.
    v.segments = {{{"ref_x", "ref_y", ""}, {"xr_x", "xr_y", ""}, 0.6 * R_, {0.95f, 0.45f, 0.05f, 1}, 0.05 * R_, 0.1},
                  {{"ref_x", "ref_y", ""}, {"yr_x", "yr_y", ""}, 0.6 * R_, {0.1f, 0.3f, 0.9f, 1}, 0.05 * R_, 0.1}};
    v.hud = {{"e_rx [m]", "err_rx"}, {"e_ry [m]", "err_ry"}};
    v.trace_width_m = 0.2 * circle.width_m + 0.01 * R_;
    v.marker_radius_m = 0.12 * R_;
    // The base, the circle and the offset start in view.
    v.frame_points = {Vector3d(-0.15, -0.15, 0), Vector3d(0.15, 0.15, 0), Vector3d(C0_[0] + 1.3 * R_, C0_[1] + 1.3 * R_, 0),
                      Vector3d(C0_[0] - 1.3 * R_, C0_[1] - 1.3 * R_, 0)};
    v.keep_in_view = {"ee", "link2"};
    v.view = View::kTopDown;
    PlotSeries path{"end effector (q_off)", "ee_y", kMeasured, 0, false, {}, {}, 2, "ee_x"};
    PlotSeries want{"circle", "", kDesired, 2, false, {}, {}};
    for (const auto& p : circle.points_W) want.x.push_back(p[0]), want.y.push_back(p[1]);
    v.plots = {
        {"task_error.png", "Task-frame errors from q_off (trial 3)", "error [m]",
         {trialSeries(run, "e_rx (tangent)", "err_rx", kMeasured, 0), trialSeries(run, "e_ry (normal)", "err_ry", kMeasured, 1),
          trialSeries(run, "exp(-t/tau_x) e_rx(0)", "e_rx_cf", kClosedForm, 0),
          trialSeries(run, "exp(-t/tau_y) e_ry(0)", "e_ry_cf", kClosedForm, 1)}},
        {"path.png", "Path in the plane", "y [m]", {path, want}, "x [m]"},
        {"joint_velocity.png", "Joint velocity commands (q_off)", "q' [rad/s]",
         {trialSeries(run, "q1'", "u_q1", kMeasured, 0), trialSeries(run, "q2'", "u_q2", kMeasured, 1)}},
        {"matched_error.png", "Tracking error |e| from the matched starts", "|e| [m]",
         {matchedError(run, 0, "elbow up", 0), matchedError(run, 1, "elbow down", 1)}},
    };
    return v;
  }

 private:
  // The exercise's path (10) and frame (16) with s = v t: p_d = C0 + R (cos(s/R), -sin(s/R)),
  // x_r = (-sin(s/R), -cos(s/R)) (tangent, clockwise), y_r = (cos(s/R), -sin(s/R)) (outward).
  Vector2d pd(double t) const { return C0_ + R_ * Vector2d(std::cos(v_ * t / R_), -std::sin(v_ * t / R_)); }
  Matrix2d frame(double t) const {
    const double c = std::cos(v_ * t / R_), s = std::sin(v_ * t / R_);
    Matrix2d F;
    F << -s, c, -c, -s;
    return F;
  }
  Vector2d expected(double t, int trial) const {
    if (trial < 2) return Vector2d::Zero();
    return Vector2d(e0_[0] * std::exp(-k_[0] * t), e0_[1] * std::exp(-k_[1] * t));
  }
  double maxStartError(const Run& run, int trial) const {
    return (run.first(trial).get({"ee_x", "ee_y"}) - (C0_ + Vector2d(R_, 0))).norm();
  }
  PlotSeries matchedError(const Run& run, int trial, const char* label, int colour) const {
    return {label, "", kMeasured, colour, false, run.series("t", trial), trackingErrors(run, trial, task_), trial};
  }

  Vector2d l_, C0_, q_off_, q_up_, q_down_, k_, e0_;
  double R_ = 1, v_ = 1;
  PlanarTask task_;
};

class Planar2rCircle final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"planar2r_circle", "004 ex. 3", "2R planar, horizontal plane", "models/planar2r.xml", "plant",
            "Planar 2R tracking a circle (centre C0, radius R) clockwise at speed v by joint velocities in the\n"
            "task frame rotating with the path: the tangential and normal errors decay as exp(-t/tau_x) and\n"
            "exp(-t/tau_y). Trials: matched start elbow up, elbow down, and the offset start q0 (q_off).\n"
            "Any joint-velocity controller can be graded on it (--controller): the checks read the plant.",
            0.5, 1e-4, {0, M_PI / 6}, {0, 0}, true, 4, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("L1", 0.5, "m", "length of link 1").positive(),
        ParamSpec::number("L2", 0.5, "m", "length of link 2").positive(),
        ParamSpec::vector("C0", {0.2, 0.3}, "m", "centre of the circle"),
        ParamSpec::number("R", 0.15, "m", "radius of the circle").positive(),
        ParamSpec::number("v", 3, "m/s", "speed along the path").positive(),
        ParamSpec::number("tau_x", 0.1, "s", "time constant of the tangential error").positive(),
        ParamSpec::number("tau_y", 0.05, "s", "time constant of the normal error").positive(),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::planarLinkLength("L1", 1), Binding::planarLinkLength("L2", 2)};
  }

  Plan plan(const Setup& s) const override { return planWith<Planar2rCircleAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makePlanar2rCircle() { return std::make_unique<Planar2rCircle>(); }

}  // namespace robosim::scenarios
