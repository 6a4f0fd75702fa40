// Scenario task_priority_energy (seed 003 ex. 2b): the planar 3R in a vertical plane realizes a
// primary task acceleration of its end effector (m = 2 < n = 3) exactly, with the torque closest
// to the energy-shaping torque tau_N = g - (alpha/2) M q' of ex. 2a in one of three norms, eqs.
// (23), (26), (28); one trial per variant, side by side. Measured on the plant: the realized task
// acceleration (MuJoCo's forward dynamics) against the commanded one at every row, each torque's
// excess cost over the cheapest torque realizing the task in its own norm (a line search over the
// null space), and the task error against the closed form of e'' + KD e' + KP e = 0.
#include <algorithm>
#include <cmath>

#include "controllers/task_priority_energy.h"
#include "core/mujoco_handles.h"
#include "core/trajectory.h"
#include "scenarios/catalog.h"
#include "scenarios/planar_task_error.h"
#include "scenarios/reference/planar_chain.h"
#include "scenarios/reference/second_order_response.h"

namespace robosim::scenarios {
namespace {

namespace chain = reference::planar_chain;
using controllers::TorqueNorm;
using Eigen::MatrixXd;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

struct Variant {
  const char* name;  // the seed's equation
  TorqueNorm norm;
  int cost;          // its own norm: H1, H2 or H3
  const char* label;
};
constexpr Variant kVariants[3] = {{"23", TorqueNorm::kInertiaSquared, 2, "(23) M^-2"},
                                  {"26", TorqueNorm::kIdentity, 1, "(26) I"},
                                  {"28", TorqueNorm::kInverseInertia, 3, "(28) M^-1"}};

// H_k(d) = 1/2 d^T W_k d for W_1 = I, W_2 = M^-2, W_3 = M^-1.
double cost(int k, const MatrixXd& M, const VectorXd& d) {
  if (k == 1) return 0.5 * d.squaredNorm();
  const VectorXd Minv_d = M.llt().solve(d);
  return k == 2 ? 0.5 * Minv_d.squaredNorm() : 0.5 * d.dot(Minv_d);
}

// How much 1/2 d^T W d exceeds the cheapest d + Z s over the torques realizing the same task
// acceleration (Z: the null space of J M^-1, spanned by M times the null space of J): the
// minimum of the quadratic in s, found directly rather than through the closed forms (23)-(28).
double excessCost(const MatrixXd& W, const MatrixXd& Z, const VectorXd& d) {
  const VectorXd g = Z.transpose() * W * d;
  return 0.5 * g.dot((Z.transpose() * W * Z).ldlt().solve(g));
}

// The exercise's circle, written here from its definition (the controller follows core::CirclePath).
struct CirclePoint {
  Vector2d p, v, a;  // y_d [m], y_d' [m/s], y_d'' [m/s^2]
};
CirclePoint circlePoint(const Vector2d& C, double R, double v, double t) {
  const double w = v / R, c = std::cos(w * t), s = std::sin(w * t);
  return {C + R * Vector2d(c, s), v * Vector2d(-s, c), v * w * Vector2d(-c, -s)};
}

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class TaskPriorityEnergyAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const TaskPriorityEnergyAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}, {"q3", mjJNT_HINGE}});
    s.requirePlane(-Eigen::Vector3d::UnitY(), "the vertical x-z plane", PlaneGravity::kInPlane);
    alpha_ = s.params.number("alpha");
    kp_ = s.params.number("KP");
    kd_ = s.params.number("KD");
    L_ = s.params.number("L");
    const std::string v = s.params.text("variant");
    variants_.clear();
    for (const Variant& x : kVariants) {
      if (v == "all" || v == x.name) variants_.push_back(x);
    }
    plant_ = s.plant;
    // The end effector: site 'ee' (MJCF) or body 'ee' (the URDF twin), as the controller's frame.
    ee_site_ = mj_name2id(plant_, mjOBJ_SITE, "ee");
    ee_body_ = ee_site_ >= 0 ? plant_->site_bodyid[ee_site_] : mj_name2id(plant_, mjOBJ_BODY, "ee");
    if (ee_body_ < 0) throw core::ModelError("the plant has no site or body 'ee' (the end effector)");
    // The circle starts at the end effector's position at q0 and turns about a centre R to its -x side.
    mjData* d = mj_makeData(plant_);
    const core::DataPtr guard(d);
    const VectorXd q0 = s.params.vector("q0");
    for (int i = 0; i < plant_->nq; ++i) d->qpos[i] = q0[i];
    mj_kinematics(plant_, d);
    const mjtNum* p0 = eePosition(d);
    const Vector2d y0(p0[0], p0[2]);
    R_ = s.params.number("R");
    v_ = s.params.number("v");
    C_ = y0 - Vector2d(R_, 0);
    const auto circle = std::make_shared<core::CirclePath>(C_, R_, v_, false);
    // The assessment's own helper (not a column): `this` is the assessment, which owns it.
    task_ = {"ee", [this](double t) { return circlePoint(C_, R_, v_, t).p; },
             [](double) { return Eigen::Matrix2d::Identity(); }, {'x', 'z'}};

    Plan plan;
    plan.trials = static_cast<int>(variants_.size());
    core::PointTask& task = plan.task.point.emplace();
    task.axes = {0, 2};
    task.reference = circle;
    for (const Variant& x : variants_) {
      const char* norm = x.norm == controllers::TorqueNorm::kIdentity ? "26"
                         : x.norm == controllers::TorqueNorm::kInverseInertia ? "28" : "23";
      ControllerChoice c{"task_priority_energy"};
      c.set("kp", kp_).set("kd", kd_).set("alpha", alpha_).set("norm", norm);
      plan.trial_controllers.push_back(c);
    }
    plan.traced = {"ee"};
    // Every derived column comes from one replay of the log on the plant (see replay()), computed for
    // the first column and kept, for this plan's columns only, while the log is the same.
    const auto of = sharedPass<Replay>([self](const Run& r) { return self->replay(r); });
    const auto column = [of](std::vector<double> Replay::*c) { return [of, c](const Run& r) { return of(r).*c; }; };
    plan.derived = {{"acc_x", "m/s^2", column(&Replay::acc_x)},
                    {"acc_z", "m/s^2", column(&Replay::acc_z)},
                    {"acc_cmd_x", "m/s^2", column(&Replay::cmd_x)},
                    {"acc_cmd_z", "m/s^2", column(&Replay::cmd_z)},
                    {"acc_err", "m/s^2", column(&Replay::acc_err)},
                    {"H1", "N^2 m^2", column(&Replay::H1)},
                    {"H2", "rad^2/s^4", column(&Replay::H2)},
                    {"H3", "J/s^2", column(&Replay::H3)},
                    {"excess_H1", "N^2 m^2", column(&Replay::excess_H1)},
                    {"excess_H2", "rad^2/s^4", column(&Replay::excess_H2)},
                    {"excess_H3", "J/s^2", column(&Replay::excess_H3)},
                    {"H_own", "", column(&Replay::H_own)},
                    {"e_norm", "m", column(&Replay::e_norm)},
                    {"e_cf_x", "m", column(&Replay::e_cf_x)},
                    {"e_cf_z", "m", column(&Replay::e_cf_z)},
                    {"e_cf_norm", "m", column(&Replay::e_cf_norm)},
                    {"T", "J", column(&Replay::T)},
                    closedFormColumn("variant", "", [self](double, int trial) { return std::atof(self->variants_[trial].name); }),
                    {"T_N_target", "J", [self, of](const Run& r) {
                       // T_N(t) = T(0) e^(-alpha t), from each trial's first logged kinetic energy.
                       const Replay& R = of(r);
                       const auto t = r.series("t"), trial = r.series("trial");
                       std::vector<double> v(t.size());
                       for (size_t k = 0; k < t.size(); ++k) {
                         v[k] = R.T0[static_cast<int>(trial[k]) - 1] * std::exp(-self->alpha_ * t[k]);
                       }
                       return v;
                     }}};
    // The circle's point, from the exercise's closed form (not a law's signal), for the pictures.
    plan.derived.push_back(closedFormColumn("ref_x", "m", [self](double t, int) { return circlePoint(self->C_, self->R_, self->v_, t).p[0]; }));
    plan.derived.push_back(closedFormColumn("ref_z", "m", [self](double t, int) { return circlePoint(self->C_, self->R_, self->v_, t).p[1]; }));
    for (const Variant& x : variants_) {
      const std::string Hk = "H" + std::to_string(x.cost);
      plan.own_law_checks.push_back("min_" + Hk + "_t0");
      plan.own_law_checks.push_back("excess_" + Hk + "_" + x.name);
    }
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    std::vector<std::string> names;
    for (const Variant& x : variants_) names.push_back(x.name);
    r.value("variants", names);

    // The realized task acceleration equals the commanded one at every logged row.
    const bool held = run.settings().timing == sim::ControlTiming::kSampled &&
                      run.settings().control_period_s > run.settings().dt_s * (1 + 1e-9);
    const auto err = run.series("acc_err"), cx = run.series("acc_cmd_x"), cz = run.series("acc_cmd_z");
    double err_max = 0, scale = 1;
    for (size_t k = 0; k < err.size(); ++k) {
      err_max = std::max(err_max, err[k]);
      scale = std::max(scale, std::hypot(cx[k], cz[k]));
    }
    r.value("task_acc_err_max", err_max);
    if (held) {
      r.notApplicable("task_acc_err_max", "the command is held over the control period, so between control instants "
                                          "it is not the one computed at the logged state");
    } else {
      r.check("task_acc_err_max", 0.0, err_max, 1e-9 * scale,
              "max over every row of |J q'' + J' q' - (y''_d + KD e' + KP e)|: q'' from MuJoCo's forward dynamics "
              "(mj_forward) under the logged torque, the tip acceleration of the planar chain by hand, y_d the circle");
    }

    // Costs at t = 0, where every trial is in the same state: each torque in each norm.
    for (int k = 1; k <= 3; ++k) {
      std::vector<double> c;
      for (size_t i = 0; i < variants_.size(); ++i) c.push_back(run.first(static_cast<int>(i))["H" + std::to_string(k)]);
      r.value("cost_H" + std::to_string(k), c);
    }
    // The task error: e'' + KD e' + KP e = 0 from e(0), e'(0) of each trial.
    const auto deviation = [this](const Run& x) {
      double d = 0;
      for (int i = 0; i < x.trials(); ++i) {
        const auto [b, e] = x.rowsOf(i);
        for (size_t k = b; k < e; ++k) {
          const Row row(x.log(), k);
          const Vector2d err = taskError(row, task_);
          d = std::max({d, std::abs(err[0] - row["e_cf_x"]), std::abs(err[1] - row["e_cf_z"])});
        }
      }
      return VectorXd::Constant(1, d);
    };
    r.value("task_err_max_dev", deviation(run)[0]);
    // Small against the error itself: its peak over the run.
    double e_peak = 0;
    for (double e : run.series("e_cf_norm")) e_peak = std::max(e_peak, e);
    r.compare(run, "task_err_max_dev", VectorXd::Zero(1), deviation, 1e-9,
              "max over the run of |e - e_cf| per axis, e = y_d - y of the plant's end effector, e_cf the closed form of "
              "e'' + KD e' + KP e = 0 from the trial's e(0), e'(0), every row of every variant (t_end included)",
              e_peak);
    const auto final_errors = [](const Run& x) {
      VectorXd e(x.trials());
      for (int i = 0; i < x.trials(); ++i) e[i] = x.lastOf(i)["e_norm"];
      return e;
    };
    // |e(t_end)| is covered by the deviation check above (it includes the last row); a comparison of
    // two numbers near zero on its own would measure only the discretization error.
    r.value("e_final", final_errors(run));
  }

  // Each variant of the exercise's law: its torque the cheapest in its norm H_k among the torques
  // that realize the task (another law is not that variant: the task's checks above grade it).
  void evaluateOwnLaw(const Run& run, Report& r) const override {
    const bool held = run.settings().timing == sim::ControlTiming::kSampled &&
                      run.settings().control_period_s > run.settings().dt_s * (1 + 1e-9);
    for (size_t i = 0; i < variants_.size(); ++i) {
      const Variant& x = variants_[i];
      const std::string Hk = "H" + std::to_string(x.cost);
      // The cheapest torque in H_k, searched along the null space from another variant's torque
      // (the same line: every torque that realizes the task lies on it).
      const Row own = run.first(static_cast<int>(i)), other = run.first(static_cast<int>((i + 1) % variants_.size()));
      const std::string check = "min_" + Hk + "_t0";
      if (variants_.size() > 1) {
        const double H_min = other[Hk] - other["excess_" + Hk];
        r.check(check, H_min, own[Hk], 1e-9 * (1 + own[Hk]),
                std::string("at t = 0: the minimum of ") + Hk +
                    " over all torques realizing the task (the quadratic minimized along the null space of J M^-1 "
                    "through eq. (" + variants_[(i + 1) % variants_.size()].name +
                    ")'s torque, the plant's M and J) vs " + Hk + " of eq. (" + x.name + ")'s torque");
      } else {
        r.notApplicable(check, "one variant: no other variant's torque to search from (excess_" + Hk + "_" + x.name +
                                   " checks the minimum at every row)");
      }
      const auto excess = run.series("excess_" + Hk, static_cast<int>(i)), H = run.series(Hk, static_cast<int>(i));
      double ex = 0, h = 0;
      for (size_t k = 0; k < excess.size(); ++k) ex = std::max(ex, excess[k]), h = std::max(h, H[k]);
      const std::string name = std::string("excess_") + Hk + "_" + x.name;
      if (held) {
        r.notApplicable(name, "the torque is held over the control period: between control instants it was not "
                              "computed at the logged state");
      } else {
        r.check(name, 0.0, ex, 1e-9 * (1 + h),
                std::string("max over the run of ") + Hk + " of eq. (" + x.name + ")'s torque above the minimum of " + Hk +
                    " among torques realizing the same task acceleration, at each logged state");
      }
    }

  }

  Visuals visuals(const Run& run) const override {
    Visuals v;
    v.lines = downArrow(Vector3d(-0.8 * L_, 0, 0.6 * L_), 1.2 * L_, 0.03 * L_);  // gravity
    // The circle y_d, drawn once.
    for (int k = 0; k < 64; ++k) {
      const double period = 2 * M_PI * R_ / v_;
      const Vector2d a = circlePoint(C_, R_, v_, period * k / 64).p, b = circlePoint(C_, R_, v_, period * (k + 1) / 64).p;
      v.lines.push_back({{Vector3d(a[0], -0.05, a[1]), Vector3d(b[0], -0.05, b[1])}, {0.1f, 0.6f, 0.2f, 1}, 0.012});
    }
    v.trace = "ee";
    v.trace_window_s = 3.5;
    v.marker_columns = {"ref_x", "", "ref_z"};
    v.marker_radius_m = 0.04;
    const bool own_law = run.exerciseController();
    v.hud = {{"variant (eq.)", "variant"}, {"|e| [m]", "e_norm"}, {"own-norm cost H", "H_own"}, {"T [J]", "T"}};
    if (!own_law) v.hud = {{"|e| [m]", "e_norm"}, {"T [J]", "T"}};
    v.frame_points = {Vector3d(-1.0 * L_, 0, -1.5 * L_), Vector3d(3.2 * L_, 0, 1.5 * L_)};
    v.view = View::kFront;
    const int n = run.trials();
    std::vector<PlotSeries> err, own, energy, acc;
    for (int i = 0; i < n; ++i) {
      const Variant& x = variants_[i];
      const std::string label = own_law ? std::string(x.label) : run.controllerName() + ", trial " + std::to_string(i + 1);
      err.push_back(trialSeries(run, label, "e_norm", kMeasured, i, i));
      own.push_back(trialSeries(run, label + ": H" + std::to_string(x.cost), "H_own", kMeasured, i, i));
      energy.push_back(trialSeries(run, label, "T", kMeasured, i, i));
      acc.push_back(trialSeries(run, label, "acc_err", kMeasured, i, i));
    }
    err.push_back(trialSeries(run, "closed form", "e_cf_norm", kClosedForm, 5, 0));
    energy.push_back(trialSeries(run, "T(0) exp(-alpha t)", "T_N_target", kClosedForm, 5, 0));
    v.plots = {
        {"variants_task_error.png", "Task error |y_d - y| of each variant, and e'' + KD e' + KP e = 0", "|e| [m]", err},
        {"variants_cost.png", "Each variant's cost in its own norm (each at its own state)",
         "H2 [rad^2/s^4], H1 [N^2 m^2], H3 [J/s^2]", own, "t [s]", true},
        {"kinetic_energy.png", "Kinetic energy of each variant (the secondary aims at T(0) exp(-alpha t))", "T [J]", energy},
        {"task_acceleration_error.png", "|realized - commanded task acceleration| (MuJoCo forward dynamics)",
         "[m/s^2]", acc, "t [s]", true},
    };
    return v;
  }

 private:
  // Everything the checks and plots measure, from one pass over the log on (a copy of) the plant.
  struct Replay {
    std::vector<double> acc_x, acc_z, cmd_x, cmd_z, acc_err, H1, H2, H3, excess_H1, excess_H2, excess_H3, H_own, e_norm,
        e_cf_x, e_cf_z, e_cf_norm, T;
    std::vector<double> T0;  // each trial's kinetic energy at its first row [J]
  };

  Replay replay(const Run& run) const {
    Replay R;
    const int nv = plant_->nv;
    const VectorXd l = VectorXd::Constant(3, L_);
    std::vector<std::string> u_cols;
    for (int i = 1; i <= 3; ++i) u_cols.push_back("u_q" + std::to_string(i));
    std::vector<reference::SecondOrderResponse> ex, ez;
    R.T0.assign(run.trials(), 0.0);
    MatrixXd M(nv, nv), Jfull(3, nv), J(2, nv);
    int started = -1;  // the trial whose first row the replay has seen last
    replayStates(run, plant_, [&](const Row& row, mjModel* m, mjData* d) {
      const int trial = row.trial();
      const VectorXd q = Eigen::Map<const VectorXd>(d->qpos, nv), qd = Eigen::Map<const VectorXd>(d->qvel, nv);
      const VectorXd u = row.get(u_cols);
      mj_energyVel(m, d);
      const double T = d->energy[1];
      mj_fullM(m, M.data(), d->qM);  // symmetric: row/column order does not matter
      mj_jac(m, d, Jfull.data(), nullptr, eePosition(d), ee_body_);
      const MatrixXd Jrow = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          Jfull.data(), 3, nv);
      J.row(0) = Jrow.row(0);
      J.row(1) = Jrow.row(2);
      const VectorXd passive = Eigen::Map<const VectorXd>(d->qfrc_passive, nv);
      // q'' under the logged torque: MuJoCo's forward dynamics.
      for (int i = 0; i < nv; ++i) d->qfrc_applied[i] = u[i];
      mj_forward(m, d);
      const VectorXd qdd = Eigen::Map<const VectorXd>(d->qacc, nv);
      // g(q): the bias force at rest.
      for (int i = 0; i < nv; ++i) d->qvel[i] = 0;
      mj_fwdVelocity(m, d);
      const VectorXd g = Eigen::Map<const VectorXd>(d->qfrc_bias, nv);
      const VectorXd tau_N = g - passive - 0.5 * alpha_ * M * qd;
      const VectorXd dtau = u - tau_N;

      const Vector2d acc = chain::acceleration(l, q, qd, qdd);
      const Vector2d y(row["ee_x"], row["ee_z"]), yd_dot = J * qd;
      const CirclePoint ref = circlePoint(C_, R_, v_, row.t());
      const Vector2d cmd = ref.a + kd_ * (ref.v - yd_dot) + kp_ * (ref.p - y);
      if (trial != started) {  // the trial's first row
        ex.resize(trial + 1, reference::SecondOrderResponse(kp_, kd_, 0, 0));
        ez.resize(trial + 1, reference::SecondOrderResponse(kp_, kd_, 0, 0));
        ex[trial] = reference::SecondOrderResponse(kp_, kd_, ref.p[0] - y[0], ref.v[0] - yd_dot[0]);
        ez[trial] = reference::SecondOrderResponse(kp_, kd_, ref.p[1] - y[1], ref.v[1] - yd_dot[1]);
        R.T0[trial] = T;
        started = trial;
      }
      const int own = variants_[trial].cost;
      R.acc_x.push_back(acc[0]);
      R.acc_z.push_back(acc[1]);
      R.cmd_x.push_back(cmd[0]);
      R.cmd_z.push_back(cmd[1]);
      R.acc_err.push_back((acc - cmd).norm());
      R.H1.push_back(cost(1, M, dtau));
      R.H2.push_back(cost(2, M, dtau));
      R.H3.push_back(cost(3, M, dtau));
      R.H_own.push_back(cost(own, M, dtau));
      const MatrixXd Z = M * Eigen::FullPivLU<MatrixXd>(J).kernel(), Minv = M.inverse();
      R.excess_H1.push_back(excessCost(MatrixXd::Identity(nv, nv), Z, dtau));
      R.excess_H2.push_back(excessCost(Minv * Minv, Z, dtau));
      R.excess_H3.push_back(excessCost(Minv, Z, dtau));
      R.e_norm.push_back((ref.p - y).norm());
      const Vector2d e_cf(ex[trial].value(row.t()), ez[trial].value(row.t()));
      R.e_cf_x.push_back(e_cf[0]);
      R.e_cf_z.push_back(e_cf[1]);
      R.e_cf_norm.push_back(e_cf.norm());
      R.T.push_back(T);
    });
    return R;
  }

  double alpha_ = 1, kp_ = 0, kd_ = 0, L_ = 1, R_ = 0.25, v_ = 0.5;
  Vector2d C_ = Vector2d::Zero();  // the circle's centre (x, z) [m]
  std::vector<Variant> variants_;
  const mjModel* plant_ = nullptr;
  int ee_site_ = -1, ee_body_ = -1;
  const mjtNum* eePosition(const mjData* d) const {
    return ee_site_ >= 0 ? d->site_xpos + 3 * ee_site_ : d->xpos + 3 * ee_body_;
  }
  PlanarTask task_;
};

class TaskPriorityEnergy final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"task_priority_energy", "003 ex. 2b", "3R planar, vertical plane (gravity -z)",
            "models/planar3r_vertical.xml", "plant",
            "Planar 3R in a vertical plane: the end effector tracks a circle (primary task acceleration\n"
            "y''_d + KD e' + KP e, realized exactly) with the torque closest to energy shaping,\n"
            "tau_N = g - (alpha/2) M q', in the norm of eq. (23) (M^-2), (26) (identity) or (28) (M^-1);\n"
            "variant=all runs the three side by side, one trial each (video at double speed).",
            3.0, 1e-3, {0.3, -0.5, 0.8}, {1, -1, 0.5}, false, 0.5, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::choice("variant", "all", {"all", "23", "26", "28"},
                          "torque solution: eq. (23), (26), (28), or all three as trials"),
        ParamSpec::number("alpha", 2, "1/s", "rate of the kinetic-energy decay T' = -alpha T that tau_N aims at").positive(),
        ParamSpec::number("KP", 100, "1/s^2", "task PD proportional gain (both axes)").nonNegative(),
        ParamSpec::number("KD", 20, "1/s", "task PD derivative gain (both axes)").nonNegative(),
        ParamSpec::number("R", 0.25, "m", "radius of the end effector's circle: it starts at the start point, centre R to its -x side").positive(),
        ParamSpec::number("v", 0.5, "m/s", "speed along the circle (counter-clockwise in x-z)").positive(),
        ParamSpec::number("L", 1, "m", "length of each link").positive(),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::planarLinkLength("L", 1), Binding::planarLinkLength("L", 2), Binding::planarLinkLength("L", 3)};
  }

  Plan plan(const Setup& s) const override { return planWith<TaskPriorityEnergyAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeTaskPriorityEnergy() { return std::make_unique<TaskPriorityEnergy>(); }

}  // namespace robosim::scenarios
