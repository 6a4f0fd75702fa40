// Scenario rp_min_time (seed 002 ex. 2): the planar RP robot moves rest-to-rest from Pi to Pf on
// the minimum-time coordinated joint trajectory under per-joint velocity and acceleration bounds
// (bang-bang or bang-coast-bang per joint as the data decide, uniform time scaling to the slowest
// joint), followed by joint velocities q̇ = q̇_d + k (q_d - q). The Cartesian path is curved; the
// manipulability w = |det J| = |q2| changes along it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/min_time_trajectory.h"
#include "core/model_terms.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/min_time.h"
#include "scenarios/reference/rp_planar.h"

namespace robosim::scenarios {
namespace {

namespace rp = reference::rp_planar;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class RpMinTimeAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const RpMinTimeAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_SLIDE, Eigen::Vector3d::UnitX()}});  // q2 along link 2's x
    s.requirePlane(Eigen::Vector3d::UnitZ(), "the horizontal x-y plane", PlaneGravity::kNormalOrOff);
    const ParamSet& p = s.params;
    Pi_ = p.vector("Pi"), Pf_ = p.vector("Pf"), V_ = p.vector("Vmax"), A_ = p.vector("Amax");
    if (V_.size() != 2 || A_.size() != 2) throw ParamError("Vmax and Amax need one bound per joint (2 entries each)");
    if (!(Pi_.norm() > 0) || !(Pf_.norm() > 0)) throw ParamError("Pi and Pf must differ from the origin (the RP's singularity, q2 = 0)");
    // Inverse kinematics with q2 > 0: q1 = atan2(py, px), q2 = |p|.
    qi_ = Vector2d(std::atan2(Pi_[1], Pi_[0]), Pi_.norm());
    // q1 the short way round: a rotation of more than pi would not be minimum time.
    qf_ = Vector2d(qi_[0] + std::remainder(std::atan2(Pf_[1], Pf_[0]) - qi_[0], 2 * M_PI), Pf_.norm());
    const int slide = mj_name2id(s.plant, mjOBJ_JOINT, "q2");
    if (s.plant->jnt_limited[slide]) {
      const double lo = s.plant->jnt_range[2 * slide], hi = s.plant->jnt_range[2 * slide + 1];
      for (const auto& [what, q2] : {std::pair<const char*, double>{"Pi", qi_[1]}, {"Pf", qf_[1]}}) {
        if (q2 < lo || q2 > hi) {
          char msg[200];
          std::snprintf(msg, sizeof(msg), "%s is %g m from the base, outside the prismatic joint's range [%g, %g] m", what, q2, lo, hi);
          throw ParamError(msg);
        }
      }
    }
    traj_ = std::make_shared<core::MinTimeJointTrajectory>(qi_, qf_, V_, A_);
    Plan plan;
    plan.task.command = core::CommandKind::kJointVelocity;
    plan.task.joints = {"q1", "q2"};
    plan.task.joint_reference = traj_;
    plan.controller = {"joint_velocity_tracking"};
    plan.controller.set("k", p.number("k"));
    // The start: the inverse kinematics of Pi unless q0 is set (an offset start that k removes).
    plan.starts = {{p.wasSet("q0") ? VectorXd(p.vector("q0")) : VectorXd(qi_), p.vector("qd0")}};
    plan.traced = {"ee"};
    const mjModel* plant = s.plant;
    plan.derived = {
        // w = sqrt(det(J J^T)) from MuJoCo's Jacobian of the plant's site, at every row.
        {"w", "m", [plant](const Run& r) {
           core::ModelTerms terms(plant, {"ee"});
           const auto q1 = r.series("q1"), q2 = r.series("q2");
           std::vector<double> w(q1.size());
           const double zero[2] = {0, 0};
           for (size_t k = 0; k < q1.size(); ++k) {
             const double q[2] = {q1[k], q2[k]};
             terms.evaluate(q, zero);
             const Eigen::Matrix2d J = terms.frame(0).J.topLeftCorner(2, 2);
             w[k] = std::sqrt((J * J.transpose()).determinant());
           }
           return w;
         }},
        differenced("q1_dot", "q1_ddot", "rad/s^2"), differenced("q2_dot", "q2_ddot", "m/s^2"),
        {"line_dev", "m", [self](const Run& r) {
           const auto x = r.series("ee_x"), y = r.series("ee_y");
           std::vector<double> d(x.size());
           for (size_t k = 0; k < x.size(); ++k) d[k] = self->segmentDistance(Vector2d(x[k], y[k]));
           return d;
         }},
    };
    // The planned joint velocities and accelerations, from the task's trajectory itself (not a law's
    // signals), for the pictures.
    const auto planned = [ref = traj_](int joint, int order) {
      return [ref, joint, order](double t, int) {
        Eigen::VectorXd x(2), xd(2), xdd(2);
        ref->evaluate(t, x, xd, xdd);
        return order == 1 ? xd[joint] : xdd[joint];
      };
    };
    plan.derived.push_back(closedFormColumn("ref_q1_dot", "rad/s", planned(0, 1)));
    plan.derived.push_back(closedFormColumn("ref_q2_dot", "m/s", planned(1, 1)));
    plan.derived.push_back(closedFormColumn("ref_q1_ddot", "rad/s^2", planned(0, 2)));
    plan.derived.push_back(closedFormColumn("ref_q2_ddot", "m/s^2", planned(1, 2)));
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    // The textbook formulas, joint by joint.
    Vector2d Tj, Ta, Vp;
    for (int j = 0; j < 2; ++j) {
      const auto prof = reference::min_time::minimumTime(qf_[j] - qi_[j], V_[j], A_[j]);
      Tj[j] = prof.T, Ta[j] = prof.Ta, Vp[j] = prof.V_peak;
    }
    const double T = Tj.maxCoeff();
    const Vector2d k(Tj[0] > 0 ? T / Tj[0] : 1, Tj[1] > 0 ? T / Tj[1] : 1);
    const bool offset = run.first().get({"q1", "q2"}).isApprox(qi_, 1e-12) == false;
    const bool complete = run.last().t() >= T;
    r.value("T", traj_->duration());
    r.value("T_joint", traj_->jointTimes());
    r.value("profile", nlohmann::json({traj_->bangBang(0) ? "bang-bang" : "bang-coast-bang",
                                       traj_->bangBang(1) ? "bang-bang" : "bang-coast-bang"}));
    r.value("scale", traj_->scale());
    r.check("scale", k, traj_->scale(), 1e-12, "k_j = T / T_j from the textbook formulas vs the generator's");
    r.check("T", T, traj_->duration(), 1e-12, "max_j T_j, T_j = (|dq| A + V^2)/(A V) with a cruise (|dq| > V^2/A), else 2 sqrt(|dq|/A)");
    r.check("T_joint", Tj, traj_->jointTimes(), 1e-12, "the same formulas per joint");
    // On the plant: the last logged time at which a joint still moves faster than 1e-3 of its peak
    // speed (after T only the feedback's corrections of the integration error remain): before T by
    // at most 1e-3 V_peak / A_bar (the deceleration's tail), plus a step.
    if (!offset && complete) {
      Vector2d v_peak, tail;
      for (int j = 0; j < 2; ++j) {
        v_peak[j] = std::max(Vp[j] / k[j], 1e-300);
        tail[j] = Tj[j] > 0 ? 1e-3 * v_peak[j] / (A_[j] / (k[j] * k[j])) : 0;
      }
      const auto t = run.series("t"), v1 = run.series("q1_dot"), v2 = run.series("q2_dot");
      double t_stop = 0;
      for (size_t k = 0; k < t.size(); ++k) {
        if (std::abs(v1[k]) > 1e-3 * v_peak[0] || std::abs(v2[k]) > 1e-3 * v_peak[1]) t_stop = t[k];
      }
      r.value("T_measured", t_stop);
      r.check("T_measured", T, t_stop, run.settings().dt_s + tail.maxCoeff(),
              "the formulas' T vs the last logged time with |q_j'| > 1e-3 of its peak on the plant (within a step "
              "and the deceleration's tail)");
    }
    // Peak speed and acceleration after scaling, measured on the plant (ideal: q̇ is the command).
    // (a joint that does not move has neither).
    const Vector2d V_bar(Vp[0] / k[0], Vp[1] / k[1]);
    const Vector2d A_bar(Tj[0] > 0 ? A_[0] / (k[0] * k[0]) : 0.0, Tj[1] > 0 ? A_[1] / (k[1] * k[1]) : 0.0);
    const auto peaks = [](const Run& x, const char* a, const char* b) {
      const auto pa = x.series(a), pb = x.series(b);
      return Vector2d(std::abs(*std::max_element(pa.begin(), pa.end(), absLess)),
                      std::abs(*std::max_element(pb.begin(), pb.end(), absLess)));
    };
    // One definition per value: V_bar, A_bar (and joint 1's V1_bar, A1_bar) are the exercise's
    // figures, V_j / k_j and A_max,j / k_j^2 (the formulas); what the plant did is *_measured, the
    // largest |q'|, |q''| over the logged rows (exact on a cruise plateau, up to A_bar dt below the
    // peak of a bang-bang joint, which falls between rows).
    const Vector2d v_meas = peaks(run, "q1_dot", "q2_dot"), a_meas = peaks(run, "q1_ddot", "q2_ddot");
    r.value("V_bar", V_bar);
    r.value("A_bar", A_bar);
    r.value("V1_bar", V_bar[0]);
    r.value("A1_bar", A_bar[0]);
    r.value("V_bar_measured", v_meas);
    r.value("A_bar_measured", a_meas);
    const std::string short_run =
        "the run ends at " + core::shortNumber(run.last().t()) + " s, before the motion's end T = " + core::shortNumber(T) + " s";
    if (!complete) {
      r.skip("V_bar", short_run);
      r.skip("A_bar", short_run);
    } else if (offset) {
      r.notApplicable("V_bar", "q0 is an offset start: the feedback adds to the planned velocity");
      r.notApplicable("A_bar", "q0 is an offset start");
    } else {
      // The log samples q' every dt: the sampled peak lies within A_bar dt of the true one.
      r.compareIdealVelocity(run, "V_bar", V_bar, [peaks](const Run& x) { return VectorXd(peaks(x, "q1_dot", "q2_dot")); },
                             A_bar.maxCoeff() * run.settings().dt_s + 1e-9,
                             "V_j / k_j (V_j = V_max or |dq|/Ta), k_j = T/T_j: max |q_j'| over the logged rows (within "
                             "A_bar dt of the peak)");
      r.compareIdealVelocity(run, "A_bar", A_bar, [peaks](const Run& x) { return VectorXd(peaks(x, "q1_ddot", "q2_ddot")); },
                             1e-6, "A_max,j / k_j^2: max |q_j''| over the run (finite differences of the logged q')");
    }
    const Vector2d V = V_, A = A_;
    if (offset) r.notApplicable("limits_respected", "q0 is an offset start: the feedback's velocity jumps at t = 0");
    else r.compareIdealVelocity(run, "limits_respected", Vector2d::Zero(), [peaks, V, A](const Run& x) {
      const Vector2d v = peaks(x, "q1_dot", "q2_dot"), a = peaks(x, "q1_ddot", "q2_ddot");
      return VectorXd(Vector2d(std::max(0.0, (v - V).maxCoeff()), std::max(0.0, (a - A).maxCoeff() - 1e-9)));
    }, 1e-9, "max(|q'| - V_max, |q''| - A_max) clipped at 0 over the run: the bounds are never exceeded",
       std::min(V.minCoeff(), A.minCoeff()));  // the tightest bound
    // The midpoint: every rest-to-rest profile is symmetric about (T/2, dq/2), so q(T/2) = (q_i + q_f)/2.
    const Vector2d q_m = (qi_ + qf_) / 2, p_m = rp::position(q_m);
    if (offset) {
      r.notApplicable("p_mid", "q0 is an offset start: the path differs from the planned one while the error decays");
      r.notApplicable("line_residual_mid", "q0 is an offset start");
    } else if (const auto row = run.at(T / 2)) {
      // At the logged row nearest T/2 (each rerun has its own): the plant's tip against f(q(t)) with
      // q(t) from the textbook phase formulas (at t = T/2 exactly: the joint midpoint).
      const auto expectedAt = [this, Tj, T](double t) {
        Vector2d q;
        for (int j = 0; j < 2; ++j) {
          const auto prof = reference::min_time::minimumTime(qf_[j] - qi_[j], V_[j], A_[j]);
          q[j] = qi_[j] + reference::min_time::displacement(prof, qf_[j] - qi_[j], A_[j], Tj[j] > 0 ? T / Tj[j] : 1, t);
        }
        return Vector2d(rp::position(q));
      };
      r.value("t_mid", row->t());
      r.value("p_mid", row->get({"ee_x", "ee_y"}));
      r.value("p_mid_cf", p_m);
      r.value("line_residual_mid", lineResidual(p_m));
      const auto at_mid = [T](const Run& x) { return x.at(T / 2); };
      r.compareIdealVelocity(run, "p_mid", VectorXd::Zero(2),
                             [at_mid, expectedAt](const Run& x) {
                               const Row row = *at_mid(x);
                               return VectorXd(row.get({"ee_x", "ee_y"}) - expectedAt(row.t()));
                             },
                             1e-9,
                             "p(t) - f(q(t)) at the logged row nearest T/2, f(q) = q2 (cos q1, sin q1) and q(t) from "
                             "the phase formulas by hand; at T/2 itself q = (q_i + q_f)/2, off the segment",
                             (Pf_ - Pi_).norm());
      r.compareIdealVelocity(run, "line_residual_mid", VectorXd::Constant(1, 0.0),
                             [this, at_mid, expectedAt](const Run& x) {
                               const Row row = *at_mid(x);
                               return VectorXd::Constant(1, lineResidual(row.get({"ee_x", "ee_y"})) - lineResidual(expectedAt(row.t())));
                             },
                             1e-9,
                             "(Pf - Pi) x (p - Pi) of the plant's tip vs the same of f(q(t)) (2 px - 5 py + 7 for the "
                             "seed's data; nonzero: the path is not the segment; value: at f((q_i + q_f)/2))",
                             (Pf_ - Pi_).squaredNorm());  // the residual's unit: m^2
    }
    const auto lines = run.series("line_dev");
    r.value("max_line_deviation", *std::max_element(lines.begin(), lines.end()));
    const auto w = run.series("w"), q2 = run.series("q2");
    double dev = 0;
    for (size_t i = 0; i < w.size(); ++i) dev = std::max(dev, std::abs(w[i] - std::abs(q2[i])));
    r.value("manip_min", *std::min_element(w.begin(), w.end()));
    r.value("manip_max", *std::max_element(w.begin(), w.end()));
    r.check("manipulability", 0.0, dev, 1e-9, "max over the run of |sqrt(det(J J^T)) - |q2||, J from MuJoCo (mj_jacSite), det J = -q2 by hand");
    if (!complete) {
      r.skip("manip_range", short_run);
    } else if (!offset) {
      r.compareIdealVelocity(run, "manip_range", Vector2d(std::min(qi_[1], qf_[1]), std::max(qi_[1], qf_[1])),
                             [](const Run& x) {
                               const auto v = x.series("w");
                               return VectorXd(Vector2d(*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())));
                             },
                             1e-9, "w = q2 moves monotonically from q2,i to q2,f: its extremes are the end values");
    }
    r.value("p_final", run.last().get({"ee_x", "ee_y"}));
    if (!complete) {
      r.skip("p_final", short_run);
      return;
    }
    r.compareIdealVelocity(run, "p_final", Pf_, [](const Run& x) { return VectorXd(x.last().get({"ee_x", "ee_y"})); }, 1e-8,
                           "Pf: the trajectory ends at q_f at T and rests there");
  }

  Visuals visuals(const Run& /*run*/) const override {
    Visuals v;
    v.lines = {{{Vector3d(Pi_[0], Pi_[1], 0), Vector3d(Pf_[0], Pf_[1], 0)}}};
    v.trace = "ee";
    v.hud = {{"q1' [rad/s]", "q1_dot"}, {"q2' [m/s]", "q2_dot"}, {"w [m]", "w"}};
    // The segment, and the base with the rear of the prismatic link behind it.
    v.frame_points = {Vector3d(Pi_[0], Pi_[1], 0), Vector3d(Pf_[0], Pf_[1], 0), Vector3d(-1, -1, 0), Vector3d(1, 1, 0)};
    v.view = View::kTopDown;
    PlotSeries path{"end-effector path", "ee_y", kMeasured, 0, false, {}, {}, -1, "ee_x"};
    PlotSeries segment{"segment Pi-Pf", "", kDesired, 2, false, {Pi_[0], Pf_[0]}, {Pi_[1], Pf_[1]}};
    v.plots = {
        {"joint_velocity.png", "Joint velocities (as seed 002 Fig. 6)", "q' [rad/s | m/s]",
         {{"q1'", "q1_dot", kMeasured, 0}, {"q2'", "q2_dot", kMeasured, 1},
          {"q1' planned", "ref_q1_dot", kDesired, 0}, {"q2' planned", "ref_q2_dot", kDesired, 1}}},
        {"joint_acceleration.png", "Joint accelerations (as seed 002 Fig. 6)", "q'' [rad/s^2 | m/s^2]",
         {{"q1''", "q1_ddot", kMeasured, 0}, {"q2''", "q2_ddot", kMeasured, 1},
          {"q1'' planned", "ref_q1_ddot", kDesired, 0}, {"q2'' planned", "ref_q2_ddot", kDesired, 1}}},
        {"manipulability.png", "Manipulability w = sqrt(det J J^T)", "w [m]", {{"w", "w", kMeasured, 0}}},
        {"path.png", "Cartesian path against the straight segment", "y [m]", {path, segment}, "x [m]"},
    };
    return v;
  }

 private:
  static bool absLess(double a, double b) { return std::abs(a) < std::abs(b); }
  // q̈ from the logged q̇ by forward differences within each trial (the last row repeats).
  static DerivedColumn differenced(const std::string& from, const std::string& name, const std::string& unit) {
    return {name, unit, [from](const Run& r) {
              const auto v = r.series(from), t = r.series("t");
              std::vector<double> a(v.size(), 0.0);
              for (size_t k = 0; k + 1 < v.size(); ++k) a[k] = t[k + 1] > t[k] ? (v[k + 1] - v[k]) / (t[k + 1] - t[k]) : 0.0;
              if (v.size() > 1) a.back() = a[a.size() - 2];
              return a;
            }};
  }
  // 2 px - 5 py + 7 for the seed's data: the line through Pi and Pf, (Pf - Pi) x (p - Pi).
  double lineResidual(const Vector2d& p) const {
    const Vector2d d = Pf_ - Pi_;
    return d[0] * (p[1] - Pi_[1]) - d[1] * (p[0] - Pi_[0]);
  }
  double segmentDistance(const Vector2d& p) const {
    const Vector2d d = Pf_ - Pi_;
    const double s = std::clamp((p - Pi_).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - Pi_ - s * d).norm();
  }

  Vector2d Pi_, Pf_, V_, A_, qi_, qf_;
  std::shared_ptr<core::MinTimeJointTrajectory> traj_;
};

class RpMinTime final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"rp_min_time", "002 ex. 2", "RP planar, horizontal plane", "models/rp_planar.xml", "plant",
            "Planar RP robot moving rest-to-rest from Pi to Pf in minimum time under joint velocity and\n"
            "acceleration bounds: each joint bang-bang or bang-coast-bang, all scaled to the slowest joint's\n"
            "time T. The end effector follows a curved path; q0 defaults to the inverse kinematics of Pi (q2 > 0).",
            3.5, 1e-3, {std::atan2(3.0, 4.0), 5}, {0, 0}, true, 1, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::vector("Pi", {4, 3}, "m", "start point"),
        ParamSpec::vector("Pf", {-1, 1}, "m", "end point"),
        ParamSpec::vector("Vmax", {2, 2.5}, "rad/s, m/s", "joint velocity bounds"),
        ParamSpec::vector("Amax", {3, 1.5}, "rad/s^2, m/s^2", "joint acceleration bounds"),
        ParamSpec::number("k", 5, "1/s", "joint tracking gain of q' = q'_d + k (q_d - q)").nonNegative(),
    };
  }

  Plan plan(const Setup& s) const override { return planWith<RpMinTimeAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeRpMinTime() { return std::make_unique<RpMinTime>(); }

}  // namespace robosim::scenarios
