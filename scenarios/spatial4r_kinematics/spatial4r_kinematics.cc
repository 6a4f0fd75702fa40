// Scenario spatial4r_kinematics (seed 004 ex. 1-2): the 4R's DH kinematics against MuJoCo (pose
// of frame 4, geometric Jacobian), its singularities, the stretched pose and the TCP at q = 0,
// the minimum-norm q̇ realizing v_b at q = 0 and its null space; then a motion: q̇ = J_L# v_b
// realizes v_b (a straight line of O4), then a pure null-space motion (joint 4) keeps O4 still.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/joint_references.h"
#include "core/model_terms.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/dh.h"
#include "scenarios/reference/spatial4r.h"

namespace robosim::scenarios {
namespace {

namespace s4 = reference::spatial4r;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector4d;
using Eigen::VectorXd;
using J34 = Eigen::Matrix<double, 3, 4>;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class Spatial4rKinematicsAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const Spatial4rKinematicsAssessment>& /*self: no column needs it*/, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}, {"q3", mjJNT_HINGE}, {"q4", mjJNT_HINGE}});
    const ParamSet& p = s.params;
    l_ = {p.number("d1"), p.number("a2"), p.number("a3"), p.number("d4")};
    v_b_ = p.vector("v_b");
    if (v_b_.size() != 3) throw ParamError("v_b needs 3 entries (a linear velocity)");
    t_vb_ = p.number("t_vb"), rho_ = p.number("rho"), q0_ = p.vector("q0");
    // The switch from v_b to the null-space motion is blended over 0.1 s (a quintic) so that the
    // joint velocities stay smooth and RK4 keeps its order.
    blend_s_ = std::min(0.1, s.duration_s / 4);
    if (s.dt_s > t_vb_ / 10) throw ParamError("dt must resolve the v_b phase: dt <= t_vb / 10 = " + core::shortNumber(t_vb_ / 10) + " s");
    if (t_vb_ + blend_s_ > s.duration_s) throw ParamError("t_vb + the 0.1 s blend must end before --duration");
    Plan plan;
    plan.task.command = core::CommandKind::kJointVelocity;
    core::PointTask& task = plan.task.point.emplace();
    task.frame = "frame4";
    task.axes = {0, 1, 2};
    // O4 from where q0 puts it (the plant's forward kinematics), so a law that tracks positions
    // reads the same line a velocity law realizes.
    core::ModelTerms start(s.plant, {"frame4"});
    const VectorXd qd_zero = VectorXd::Zero(4);
    start.evaluate(q0_.data(), qd_zero.data());
    reference_ = std::make_shared<core::BlendedVelocityReference>(v_b_, Vector3d::Zero(), t_vb_, blend_s_, start.frame(0).p);
    task.reference = reference_;
    plan.task.null_velocity =
        std::make_shared<core::BlendedVelocityReference>(Vector4d::Zero(), Vector4d(0, 0, 0, rho_), t_vb_, blend_s_);
    plan.controller = {"min_norm_velocity"};
    plan.traced = {"frame4", "tcp"};
    // The tip velocity the task prescribes (the reference's, not a law's signal), for the pictures.
    const auto velocity = [ref = reference_](int axis) {
      return [ref, axis](double t, int) {
        Vector3d x, xd, xdd;
        ref->evaluate(t, x, xd, xdd);
        return xd[axis];
      };
    };
    plan.derived = {closedFormColumn("ref_vx", "m/s", velocity(0)), closedFormColumn("ref_vz", "m/s", velocity(2))};
    plan.reads = {"u_q1", "u_q2", "u_q3", "u_q4"};  // the commands
    return plan;
  }

  void evaluate(const Run& run, Report& r) const override {
    core::ModelTerms terms(run.plant(), {"frame4", "tcp"});
    const auto at = [&terms](const Vector4d& q) {
      const Vector4d zero = Vector4d::Zero();
      terms.evaluate(q.data(), zero.data());
    };
    // The DH chain and the hand-derived formulas against MuJoCo at 200 configurations.
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    double dh_err = 0, fk_err = 0, jl_err = 0, ja_err = 0, det_err = 0;
    for (int k = 0; k < 200; ++k) {
      const Vector4d q(u(rng), u(rng), u(rng), u(rng));
      at(q);
      const core::Frame& F = terms.frame(0);
      const Eigen::Matrix4d A = reference::dhChain({{-M_PI / 2, 0, l_.d1, q[0]}, {0, l_.a2, 0, q[1]},
                                                    {-M_PI / 2, l_.a3, 0, q[2]}, {0, 0, l_.d4, q[3]}});
      dh_err = std::max({dh_err, (A.topRightCorner<3, 1>() - F.p).cwiseAbs().maxCoeff(),
                         (A.topLeftCorner<3, 3>() - F.R).cwiseAbs().maxCoeff()});
      fk_err = std::max({fk_err, (s4::position(l_, q) - F.p).cwiseAbs().maxCoeff(),
                         (s4::rotation(q) - F.R).cwiseAbs().maxCoeff()});
      jl_err = std::max(jl_err, (s4::linearJacobian(l_, q) - F.J.topRows(3)).cwiseAbs().maxCoeff());
      ja_err = std::max(ja_err, (s4::angularJacobian(q) - F.J.bottomRows(3)).cwiseAbs().maxCoeff());
      det_err = std::max(det_err, std::abs(s4::linearJacobianDet(l_, q) - F.J.topLeftCorner(3, 3).determinant()));
    }
    r.value("dh_vs_model_max_err", std::max(dh_err, fk_err));
    r.check("dh_chain", 0.0, dh_err, 1e-12, "0A4 as the product of the DH rows (Tab. 1) vs frame4 of MuJoCo, 200 random q (max |entry|)");
    r.check("fk_closed_form", 0.0, fk_err, 1e-12, "p4(q) of eq. (1) and 0R4 vs MuJoCo, 200 random q");
    r.check("J_L", 0.0, jl_err, 1e-12, "J_L = dp4/dq of eq. (2) vs mj_jacSite (linear rows), 200 random q");
    r.check("J_A", 0.0, ja_err, 1e-12, "J_A = (z0 z1 z2 z3) of eq. (4) vs mj_jacSite (angular rows), 200 random q");
    r.check("det_J_L", 0.0, det_err, 1e-12, "det of J_L's first 3 columns: a2 (a3 s3 + d4 c3)(a2 c2 + a3 c23 - d4 s23) vs MuJoCo's");

    // Singularities: the roots of a3 s3 + d4 c3 = 0 drop the rank of MuJoCo's J_L (numerical SVD).
    const Eigen::Vector2d q3s = s4::singularElbowAngles(l_);
    r.value("q3_singular", q3s);
    Eigen::Vector3d sv_sing;
    for (int i = 0; i < 2; ++i) {
      at(Vector4d(0.4, -0.3, q3s[i], 0.2));
      sv_sing[i] = Eigen::JacobiSVD<J34>(J34(terms.frame(0).J.topRows(3))).singularValues()[2];
    }
    // s23 = 0 drops the rank of J_A to 2.
    at(Vector4d(0.4, 0.7, -0.7, 0.2));
    sv_sing[2] = Eigen::JacobiSVD<J34>(J34(terms.frame(0).J.bottomRows(3))).singularValues()[2];
    // The shoulder factor r = a2 c2 + a3 c23 - d4 s23 = 0 (O4 on the axis z0): with q3 fixed,
    // r = A c2 - B s2 with A = a2 + a3 c3 - d4 s3, B = a3 s3 + d4 c3, zero at q2 = atan2(A, B).
    const double q3 = -0.3, A = l_.a2 + l_.a3 * std::cos(q3) - l_.d4 * std::sin(q3), B = l_.a3 * std::sin(q3) + l_.d4 * std::cos(q3);
    at(Vector4d(0.4, std::atan2(A, B), q3, 0.2));
    const double sv_shoulder = Eigen::JacobiSVD<J34>(J34(terms.frame(0).J.topRows(3))).singularValues()[2];
    r.check("singular_ranks", Eigen::Vector4d::Zero(), Eigen::Vector4d(sv_sing[0], sv_sing[1], sv_sing[2], sv_shoulder), 1e-12,
            "3rd singular value of MuJoCo's J_L at q3 = atan2(-d4, a3) (+ pi) and at r = 0 (eq. 5's two factors), and of "
            "J_A at q2 + q3 = 0 (eq. 6)");

    at(Vector4d(0, -M_PI / 2, -M_PI / 2, 0));
    r.value("p_stretch", terms.frame(0).p);
    r.check("p_stretch", Vector3d(-l_.a3, 0, l_.d1 + l_.a2 + l_.d4), terms.frame(0).p, 1e-12,
            "(-a3, 0, d1 + a2 + d4) at the stretched upward pose q_s = (0, -pi/2, -pi/2, 0), vs MuJoCo");
    at(Vector4d::Zero());
    r.value("tcp_q0", terms.frame(1).p);
    r.check("tcp_q0", Vector3d(l_.a2 + l_.a3, -0.1, l_.d1 - l_.d4 - 0.2), terms.frame(1).p, 1e-12,
            "(a2 + a3, -0.1, d1 - d4 - 0.2): 0A4(0) applied to 4p_TCP = (0, 0.1, 0.2), vs MuJoCo's site");
    const J34 JL0 = terms.frame(0).J.topRows(3);
    r.value("JL_q0", VectorXd(Eigen::Map<const VectorXd>(Eigen::Matrix<double, 3, 4, Eigen::RowMajor>(JL0).data(), 12)));
    J34 JL0_cf;
    JL0_cf << 0, -l_.d4, -l_.d4, 0, l_.a2 + l_.a3, 0, 0, 0, 0, -(l_.a2 + l_.a3), -l_.a3, 0;
    r.check("JL_q0", 0.0, (JL0_cf - JL0).cwiseAbs().maxCoeff(), 1e-12, "eq. (7) vs MuJoCo at q = 0 (max |entry|)");
    // Its null space (SVD of MuJoCo's J_L(0)): the fourth joint alone.
    const Eigen::JacobiSVD<J34> svd(JL0, Eigen::ComputeFullV);
    const Vector4d null = svd.matrixV().col(3) * (svd.matrixV()(3, 3) < 0 ? -1 : 1);
    r.value("null_space_q0", null);
    r.check("null_space_q0", Vector4d(0, 0, 0, 1), null, 1e-12, "eq. (8): N(J_L(0)) = span e4 (right singular vector of MuJoCo's J_L)");

    // The motion: the command at t = 0 and the velocity it gives O4 (MuJoCo's J_L times the logged q̇).
    const bool at_zero = q0_.isZero();
    const Vector4d qd_b = run.first().get({"u_q1", "u_q2", "u_q3", "u_q4"});
    r.value("qd_b", qd_b);
    if (at_zero) {
      r.check("qd_b", s4::minimumNormAtZero(l_, v_b_), qd_b, 1e-12, "eq. (9) solved by hand: J_L(0)^# v_b, vs the command at t = 0");
    } else {
      r.notApplicable("qd_b", "q0 is not 0: eq. (9) is the solution at q = 0");
    }
    at(Vector4d(run.first().get({"q1", "q2", "q3", "q4"})));
    const Vector3d v0 = terms.frame(0).J.topRows(3) * Vector4d(run.first().get({"q1_dot", "q2_dot", "q3_dot", "q4_dot"}));
    r.value("v_achieved", v0);
    r.compareIdealVelocity(run, "v_achieved", v_b_,
                           [](const Run& x) {
                             core::ModelTerms t(x.plant(), {"frame4"});
                             const Vector4d q = x.first().get({"q1", "q2", "q3", "q4"});
                             const Vector4d qd = x.first().get({"q1_dot", "q2_dot", "q3_dot", "q4_dot"});
                             t.evaluate(q.data(), qd.data());
                             return VectorXd(t.frame(0).J.topRows(3) * qd);
                           },
                           1e-12, "v_b: J_L(q(0)) q'(0), MuJoCo's Jacobian times the plant's velocity at t = 0");
    // Phase 1: O4 on the line p(0) + v_b t while J_L# v_b is commanded, as long as the line stays
    // in the regular workspace: between the reach spheres about the shoulder (0, 0, d1), radii
    // |a2 -+ sqrt(a3^2 + d4^2)| (where a3 s3 + d4 c3 = 0), and off the axis z0 (r = 0).
    const Vector3d p0 = run.first().get({"frame4_x", "frame4_y", "frame4_z"});
    const double e = std::hypot(l_.a3, l_.d4), r_max = l_.a2 + e, r_min = std::abs(l_.a2 - e);
    double t_reg = t_vb_;
    for (int k = 0; k * 1e-5 <= t_vb_; ++k) {
      const double t = k * 1e-5;
      const Vector3d p = p0 + v_b_ * t, d = p - Vector3d(0, 0, l_.d1);
      if (d.norm() >= r_max || d.norm() <= r_min || std::hypot(p[0], p[1]) <= 1e-9) {
        t_reg = t;
        break;
      }
    }
    // Up to the singular instant the commanded joint speeds grow without bound: the line is checked
    // up to 90 % of it, where the integration is still resolved.
    const double t_line = t_reg < t_vb_ ? 0.9 * t_reg : t_vb_;
    if (t_reg < t_vb_) {
      char msg[320];
      std::snprintf(msg, sizeof(msg),
                    "v_b cannot be realized for t_vb = %g s: the line p4(0) + v_b t reaches a singularity of J_L (the "
                    "workspace boundary or the axis z0) at t = %.6g s; the line is checked up to %.6g s",
                    t_vb_, t_reg, t_line);
      r.note(msg);
    }
    r.value("vb_regular_until", t_reg);
    const auto line_dev = [this, t_line](const Run& x) {
      const auto t = x.series("t"), px = x.series("frame4_x"), py = x.series("frame4_y"), pz = x.series("frame4_z");
      const Vector3d p0(px[0], py[0], pz[0]);
      double d = 0;
      for (size_t k = 0; k < t.size() && t[k] <= t_line; ++k) d = std::max(d, (Vector3d(px[k], py[k], pz[k]) - p0 - v_b_ * t[k]).norm());
      return VectorXd::Constant(1, d);
    };
    r.value("vb_line_deviation", line_dev(run)[0]);
    r.compareIdealVelocity(run, "vb_line_deviation", VectorXd::Zero(1), line_dev, 1e-9,
                           "|p4(t) - p4(0) - v_b t| while the line is regular: J_L J_L# = I keeps v = v_b exactly",
                           v_b_.norm() * t_vb_);  // the distance travelled
    // Phase 2: after the blend only P z moves the robot: O4 stays, joint 4 turns.
    const double t2 = t_vb_ + blend_s_;
    const auto still = [t2](const Run& x) {
      const auto t = x.series("t"), px = x.series("frame4_x"), py = x.series("frame4_y"), pz = x.series("frame4_z");
      size_t k0 = 0;
      while (k0 + 1 < t.size() && t[k0] < t2) ++k0;
      double d = 0;
      for (size_t k = k0; k < t.size(); ++k) d = std::max(d, (Vector3d(px[k] - px[k0], py[k] - py[k0], pz[k] - pz[k0])).norm());
      return VectorXd::Constant(1, d);
    };
    // Joint 4's travel after the blend, each run from its own rows (the reruns log at dt/2, dt/4).
    const auto travel = [t2](const Run& x) {
      const auto q4 = x.series("q4"), t = x.series("t");
      const auto k2 = std::lower_bound(t.begin(), t.end(), t2 - 1e-12) - t.begin();
      return Eigen::Vector2d(q4.back() - q4[k2], t.back() - t[k2]);
    };
    const Eigen::Vector2d tr = travel(run);
    r.value("nullspace_q4_travel", tr[0]);
    r.value("nullspace_ee_drift", still(run)[0]);
    r.compareIdealVelocity(run, "nullspace_ee_drift", VectorXd::Zero(1), still, 1e-9,
                           "max |p4(t) - p4(t_vb + blend)| after the blend: P z = rho e4 and J_L e4 = 0 (O4 on axis z3)",
                           v_b_.norm() * t_vb_);
    r.compareIdealVelocity(run, "nullspace_q4_travel", VectorXd::Constant(1, rho_ * tr[1]),
                           [travel](const Run& x) { return VectorXd::Constant(1, travel(x)[0]); }, 1e-9,
                           "rho (t_end - t_vb - blend): joint 4 turns at rho in the null space");
  }

  Visuals visuals(const Run& run) const override {
    Visuals v;
    v.trace = "tcp";
    v.keep_in_view = {"frame4", "tcp"};
    // O4's path: the v_b line, then a point.
    Line o4;
    const auto x = run.series("frame4_x"), y = run.series("frame4_y"), z = run.series("frame4_z");
    for (size_t k = 0; k < x.size(); k += std::max<size_t>(1, x.size() / 60)) o4.points_W.emplace_back(x[k], y[k], z[k]);
    o4.rgba = {0.1f, 0.3f, 0.9f, 1};
    o4.width_m = 0.012;
    v.lines = {o4};
    v.hud = {{"v_x ref [m/s]", "ref_vx"}, {"v_z ref [m/s]", "ref_vz"}, {"q4 [rad]", "q4"}};
    v.frame_points = {Vector3d(0, 0, 0), Vector3d(0, 0, l_.d1)};
    v.trace_width_m = 0.008;
    v.view = View::kOblique;
    v.plots = {
        {"joints.png", "Joint angles", "q [rad]",
         {{"q1", "q1", kMeasured, 0}, {"q2", "q2", kMeasured, 1}, {"q3", "q3", kMeasured, 2}, {"q4", "q4", kMeasured, 3}}},
        {"o4_position.png", "Origin O4 of frame 4 (a line at v_b, then still)", "position [m]",
         {{"x", "frame4_x", kMeasured, 0}, {"y", "frame4_y", kMeasured, 1}, {"z", "frame4_z", kMeasured, 2}}},
        {"tcp_position.png", "TCP (it circles the axis z3 in the null-space motion)", "position [m]",
         {{"x", "tcp_x", kMeasured, 0}, {"y", "tcp_y", kMeasured, 1}, {"z", "tcp_z", kMeasured, 2}}},
    };
    return v;
  }

 private:
  s4::Lengths l_;
  Vector3d v_b_;
  VectorXd q0_;
  double t_vb_ = 0.2, rho_ = 1, blend_s_ = 0.1;
  std::shared_ptr<const core::BlendedVelocityReference> reference_;
};

class Spatial4rKinematics final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"spatial4r_kinematics", "004 ex. 1-2", "4R spatial (Franka-like)", "models/spatial4r.xml", "plant",
            "Spatial 4R: DH kinematics and geometric Jacobian against MuJoCo, singularities of J_L and J_A,\n"
            "the stretched pose and the TCP at q = 0, the minimum-norm joint velocity realizing v_b at q = 0;\n"
            "then q' = J_L# v_b for t_vb seconds (O4 moves on a line at v_b) and a pure null-space motion.",
            1.5, 1e-3, {0, 0, 0, 0}, {0, 0, 0, 0}, true, 2, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("d1", 0.333, "m", "DH d1 (shoulder height)").positive(),
        ParamSpec::number("a2", 0.45, "m", "DH a2 (upper arm)").positive(),
        ParamSpec::number("a3", 0.1, "m", "DH a3 (elbow offset)").positive(),
        ParamSpec::number("d4", 0.5, "m", "DH d4 (forearm)").positive(),
        ParamSpec::vector("v_b", {1, 0, 1}, "m/s", "linear velocity of O4 to realize"),
        ParamSpec::number("t_vb", 0.2, "s", "how long v_b is realized").positive(),
        ParamSpec::number("rho", 4, "rad/s", "speed of the null-space motion (joint 4)"),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::linkOffset("d1", "link2", Vector3d::UnitZ()), Binding::linkOffset("a2", "link3", Vector3d::UnitX()),
            Binding::linkOffset("a3", "link4", Vector3d::UnitX()), Binding::linkOffset("d4", "frame4", Vector3d::UnitZ())};
  }

  Plan plan(const Setup& s) const override { return planWith<Spatial4rKinematicsAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeSpatial4rKinematics() { return std::make_unique<Spatial4rKinematics>(); }

}  // namespace robosim::scenarios
