// Scenario elastic_joint_energy (seed 003 ex. 2c): the 2R robot with elastic joints in a vertical
// plane, motors driving the links through springs, under eq. (33): the total kinetic energy of
// links and motors, taken from MuJoCo's own energy computation (mj_energyVel), decays as
// exp(-beta t) while the motors move; near zero motor speed a damped least-squares factor takes
// over and the scenario reports how often.
#include <algorithm>
#include <cmath>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "scenarios/catalog.h"

namespace robosim::scenarios {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class ElasticJointEnergyAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const ElasticJointEnergyAssessment>& self, const Setup& s) {
    s.requireJoints({{"q1", mjJNT_HINGE}, {"q2", mjJNT_HINGE}, {"theta1", mjJNT_HINGE}, {"theta2", mjJNT_HINGE}});
    s.requirePlane(-Eigen::Vector3d::UnitY(), "the vertical x-z plane", PlaneGravity::kInPlane);
    beta_ = s.params.number("beta");
    K_ = s.params.number("K");
    Mm_ = s.params.number("Mm");
    dls_speed_ = s.params.number("dls_speed");
    const mjModel* plant = s.plant;
    Plan plan;
    plan.controller = {"elastic_energy_shaping"};
    plan.controller.set("beta", beta_).set("mu", s.params.number("mu")).set("dls_speed", s.params.number("dls_speed"));
    plan.actuated_joints = {"theta1", "theta2"};
    plan.traced = {"ee"};
    plan.derived = {kineticEnergyColumn("T_tot", plant),
                    {"T_tot_cf", "J", [self](const Run& r) {
                       const auto t = r.series("t"), T = r.series("T_tot");
                       std::vector<double> v(t.size());
                       for (size_t k = 0; k < t.size(); ++k) v[k] = T.front() * std::exp(-self->beta_ * t[k]);
                       return v;
                     }},
                    // Pointers along the motor angles: theta1 from the base, q1 + theta2 from the elbow (a
                    // spring's deflection is the angle between its link and its pointer).
                    {"elbow_x", "m", [](const Run& r) { return elbow(r, 0); }},
                    {"elbow_z", "m", [](const Run& r) { return elbow(r, 1); }},
                    closedFormColumn("pointer_y", "m", [](double, int) { return -0.08; }),
                    {"motor1_dir_x", "", [](const Run& r) { return direction(r, {"theta1"}, 0); }},
                    {"motor1_dir_z", "", [](const Run& r) { return direction(r, {"theta1"}, 1); }},
                    {"motor2_dir_x", "", [](const Run& r) { return direction(r, {"q1", "theta2"}, 0); }},
                    {"motor2_dir_z", "", [](const Run& r) { return direction(r, {"q1", "theta2"}, 1); }},
                    // |theta'| of the plant's motors (not the law's signal), for the pictures.
                    {"motor_speed_q", "rad/s", [](const Run& r) {
                       const auto a = r.series("theta1_dot"), b = r.series("theta2_dot");
                       std::vector<double> v(a.size());
                       for (size_t k = 0; k < v.size(); ++k) v[k] = std::hypot(a[k], b[k]);
                       return v;
                     }}};
    plan.reads = {"u_theta1", "u_theta2"};  // the commands
    plan.own_law_reads = {{"T_tot_model", "the total kinetic energy T_tot of the law's own model [J]"},
                           {"dls", "1 while the damped least-squares factor is in use, else 0"}};
    plan.own_law_checks = {"tau0", "T_tot_model"};
    return plan;
  }

  // Any law's: the energy at the start and its decay over the run; eq. (33)'s torque, its damped
  // factor and its model's energy are the exercise's law's own (evaluateOwnLaw).
  void evaluate(const Run& run, Report& r) const override {
    const double T0 = run.first()["T_tot"];
    r.value("Ttot0", T0);
    r.check("Ttot0", kineticEnergyByHand(run), T0, 1e-12 * (1 + T0),
            "1/2 q'^T M q' + 1/2 theta'^T Mm theta' by hand (two uniform rods, two rotors) vs MuJoCo's mj_energyVel at t = 0");
    const Row first = run.first();
    r.value("tau0", Eigen::Vector2d(first["u_theta1"], first["u_theta2"]));
    r.value("dls_active_fraction", nullptr);  // the law's own (evaluateOwnLaw)
    r.value("dls_first_t", nullptr);

    // T_tot(t) / (T_tot(t_s) exp(-beta (t - t_s))) - 1 over each stretch of steps with the exact
    // factor at both ends, t_s the stretch's start: Tdot = -beta T wherever theta' != 0. The stretches
    // are where the law's `dls` signal is 0; a law without that signal is one stretch.
    // Also counts the steps with the exact factor at both ends into *exact_steps (when given).
    const auto counted_deviation = [this](const Run& x, long* exact_steps) {
      const auto t = x.series("t"), T = x.series("T_tot");
      const auto f = x.log().hasColumn("dls") ? x.series("dls") : std::vector<double>(t.size(), 0.0);
      double d = 0;
      size_t start = 0;
      for (size_t k = 1; k < t.size(); ++k) {
        if (f[k] > 0.5 || f[k - 1] > 0.5) {
          start = k;
          continue;
        }
        if (exact_steps) ++*exact_steps;
        const double cf = T[start] * std::exp(-beta_ * (t[k] - t[start]));
        if (cf > 1e-9 * T.front()) d = std::max(d, std::abs(T[k] - cf) / cf);
      }
      return VectorXd::Constant(1, d);
    };
    const auto deviation = [&counted_deviation](const Run& x) { return counted_deviation(x, nullptr); };
    long exact_steps = 0;
    r.value("max_rel_dev", counted_deviation(run, &exact_steps)[0]);
    if (exact_steps == 0) {
      r.notApplicable("max_rel_dev", "the damped factor is in use at every step (the motors start below dls_speed): "
                                     "eq. (33)'s decay is never in force");
    } else r.compare(run, "max_rel_dev", VectorXd::Zero(1), deviation, 1e-9,
              "max of |T_tot - T_tot(t_s) exp(-beta (t - t_s))| / (T_tot(t_s) exp(-beta (t - t_s))) over the stretches "
              "where the exact factor theta'/|theta'|^2 is used (t_s: each stretch's start; the whole run if the damped "
              "factor is never used, or another law runs): Tdot_tot = -beta T_tot by eq. (31)-(33); T_tot from MuJoCo's "
              "mj_energyVel",
              1.0);
    // The damped branch gives up the decay: say so when the energy rises above its start.
    const auto T = run.series("T_tot");
    const double T_max = *std::max_element(T.begin(), T.end());
    r.value("Ttot_max", T_max);
    if (T_max > T0 * (1 + 1e-9)) {
      char msg[256];
      std::snprintf(msg, sizeof(msg), "T_tot rises to %.4g J, %.3g times T_tot(0), under %s%s", T_max, T_max / T0,
                    run.controllerName().c_str(),
                    run.log().hasColumn("dls") ? ", while the damped factor is in use (it cannot take the links' power out "
                                                 "through motors at rest)"
                                               : "");
      r.note(msg);
    }
  }

  // Eq. (33)'s own: its torque at t = 0, its damped factor's use, its model's energy.
  void evaluateOwnLaw(const Run& run, Report& r) const override {
    const Row first = run.first();
    const VectorXd q = first.get(run.qColumns()), qd = first.get(run.qdColumns());
    const double T0 = first["T_tot"];
    // The torque at t = 0 from eq. (33) as printed, tau_J = K (theta - q) by hand, M(q) and g(q) of the
    // links from MuJoCo (mj_fullM, the bias force at rest), the motor inertia Mm.
    {
      const mjModel* m = run.plant();
      mjData* d = mj_makeData(m);
      const core::DataPtr guard(d);
      for (int i = 0; i < 4; ++i) d->qpos[i] = q[i];
      mj_forward(m, d);
      Eigen::Matrix4d Mfull;
      mj_fullM(m, Mfull.data(), d->qM);
      const Eigen::Vector2d g(d->qfrc_bias[0], d->qfrc_bias[1]);
      const Eigen::Matrix2d M = Mfull.topLeftCorner<2, 2>();
      const Eigen::Vector2d ql = q.head<2>(), th = q.tail<2>(), qld = qd.head<2>(), thd = qd.tail<2>();
      const Eigen::Vector2d tau_J = K_ * (th - ql);
      const Eigen::Vector2d tau = tau_J - 0.5 * beta_ * Mm_ * thd - thd / thd.squaredNorm() * qld.dot(tau_J - g + 0.5 * beta_ * M * qld);
      const Eigen::Vector2d u0(first["u_theta1"], first["u_theta2"]);
      if (thd.norm() >= dls_speed_) {
        r.check("tau0", tau, u0, 1e-9 * (1 + tau.norm()),
                "eq. (33) at t = 0 with tau_J = K (theta - q), M(q), g(q) of the links (mj_fullM, bias at rest) vs the "
                "controller's torque (from the model's spring forces and actuated dofs)");
      } else {
        r.notApplicable("tau0", "the motors start below dls_speed: the damped factor, not eq. (33)'s");
      }
    }
    const auto dls = run.series("dls");
    double active = 0;
    for (double f : dls) active += f;
    r.value("dls_active_fraction", dls.empty() ? 0.0 : active / dls.size());
    const auto t = run.series("t");
    double first_dls = NAN;
    for (size_t k = 0; k < dls.size(); ++k) {
      if (dls[k] > 0.5) {
        first_dls = t[k];
        break;
      }
    }
    r.value("dls_first_t", std::isnan(first_dls) ? nlohmann::json(nullptr) : nlohmann::json(first_dls));  // null: never

    const auto T = run.series("T_tot"), Tm = run.series("T_tot_model");
    double diff = 0;
    for (size_t k = 0; k < T.size(); ++k) diff = std::max(diff, std::abs(Tm[k] - T[k]));
    const bool held = run.settings().timing == sim::ControlTiming::kSampled &&
                      run.settings().control_period_s > run.settings().dt_s * (1 + 1e-9);
    if (held) {
      r.notApplicable("T_tot_model", "the controller's signals are held over the control period");
    } else {
      r.check("T_tot_model", 0.0, diff, 1e-12 * (1 + T0),
              "consistency: 1/2 x'^T M x' of the controller's model terms (M from mj_fullM) vs mj_energyVel (body "
              "velocities), every row");
    }
  }

  // T_tot(0) by hand: 1/2 m |v_c|^2 + 1/2 I w^2 of the two rods, 1/2 Mm theta'^2 of the rotors.
  static double kineticEnergyByHand(const Run& run) {
    const mjModel* m = run.plant();
    const Row first = run.first();
    const VectorXd q = first.get(run.qColumns()), qd = first.get(run.qdColumns());
    const int b1 = mj_name2id(m, mjOBJ_BODY, "link1"), b2 = mj_name2id(m, mjOBJ_BODY, "link2");
    const int r1 = mj_name2id(m, mjOBJ_BODY, "rotor1"), r2 = mj_name2id(m, mjOBJ_BODY, "rotor2");
    const double l1 = m->body_pos[3 * b2], c1 = m->body_ipos[3 * b1], c2 = m->body_ipos[3 * b2];
    const double w1 = qd[0], w2 = qd[0] + qd[1];
    // Centre velocities of the rods in the plane: link 1's at c1, link 2's from the elbow.
    const Eigen::Vector2d e1(-std::sin(q[0]), std::cos(q[0])), e2(-std::sin(q[0] + q[1]), std::cos(q[0] + q[1]));
    const Eigen::Vector2d v1 = c1 * w1 * e1, v2 = l1 * w1 * e1 + c2 * w2 * e2;
    return 0.5 * m->body_mass[b1] * v1.squaredNorm() + 0.5 * m->body_inertia[3 * b1 + 2] * w1 * w1 +
           0.5 * m->body_mass[b2] * v2.squaredNorm() + 0.5 * m->body_inertia[3 * b2 + 2] * w2 * w2 +
           0.5 * m->body_inertia[3 * r1 + 2] * qd[2] * qd[2] + 0.5 * m->body_inertia[3 * r2 + 2] * qd[3] * qd[3];
  }

  Visuals visuals(const Run& run) const override {
    const bool own = run.exerciseController();
    Visuals v;
    v.lines = downArrow(Vector3d(-1.0, 0, 0.5), 1.0, 0.025);  // gravity
    // The motor pointers in front of the links (the camera looks along +y).
    MovingSegment m1;
    m1.origin = {"", "pointer_y", ""};
    m1.direction = {"motor1_dir_x", "", "motor1_dir_z"};
    m1.length_m = 0.75;
    m1.rgba = {0.95f, 0.8f, 0.05f, 1};
    m1.width_m = 0.02;
    MovingSegment m2 = m1;
    m2.origin = {"elbow_x", "pointer_y", "elbow_z"};
    m2.direction = {"motor2_dir_x", "", "motor2_dir_z"};
    v.segments = {m1, m2};
    v.trace = "ee";
    v.hud = {{"T_tot [J]", "T_tot"},   {"T_tot(0) e^-bt [J]", "T_tot_cf"}, {"q1 [rad]", "q1"},
             {"theta1 [rad]", "theta1"}, {"q2 [rad]", "q2"},                {"theta2 [rad]", "theta2"}};
    if (own) v.hud.push_back({"DLS active", "dls"});
    v.frame_points = {Vector3d(-1.2, 0, -1.0), Vector3d(2.1, 0, 1.4)};
    v.view = View::kFront;
    v.plots = {
        {"kinetic_energy.png", "Total kinetic energy (MuJoCo) and T_tot(0) exp(-beta t)", "T_tot [J]",
         {{"T_tot (mj_energyVel)", "T_tot", kMeasured, 0}, {"T_tot(0) exp(-beta t)", "T_tot_cf", kClosedForm, 1}}},
        {"kinetic_energy_log.png", "Total kinetic energy, log scale", "T_tot [J]",
         {{"T_tot (mj_energyVel)", "T_tot", kMeasured, 0}, {"T_tot(0) exp(-beta t)", "T_tot_cf", kClosedForm, 1}},
         "t [s]", true},
        {"angles.png", "Link angles q and motor angles theta", "[rad]",
         {{"q1", "q1", kMeasured, 0}, {"theta1", "theta1", kDesired, 0}, {"q2", "q2", kMeasured, 1},
          {"theta2", "theta2", kDesired, 1}}},
        {"motor_torque.png", own ? "Motor torques (eq. 33; the damped factor below dls_speed)" : "Motor torques (" + run.controllerName() + ")", "tau [N m]",
         {{"tau1", "u_theta1", kMeasured, 0}, {"tau2", "u_theta2", kMeasured, 1}}},
        {"motor_speed.png", own ? "Motor speed |theta'| (the damped factor below dls_speed)" : "Motor speed |theta'|", "|theta'| [rad/s]",
         {{"|theta'|", "motor_speed_q", kMeasured, 0}}, "t [s]", true},
    };
    return v;
  }

 private:
  // The elbow (link 2's origin) and a unit direction at the sum of the named angles, per row.
  static std::vector<double> elbow(const Run& r, int axis) {
    const auto q1 = r.series("q1");
    std::vector<double> v(q1.size());
    for (size_t k = 0; k < v.size(); ++k) v[k] = axis == 0 ? std::cos(q1[k]) : std::sin(q1[k]);
    return v;
  }
  static std::vector<double> direction(const Run& r, const std::vector<std::string>& angles, int axis) {
    std::vector<double> sum(r.log().rows(), 0.0);
    for (const auto& a : angles) {
      const auto s = r.series(a);
      for (size_t k = 0; k < sum.size(); ++k) sum[k] += s[k];
    }
    for (double& x : sum) x = axis == 0 ? std::cos(x) : std::sin(x);
    return sum;
  }

  double beta_ = 1, K_ = 100, Mm_ = 0.05, dls_speed_ = 1;
};

class ElasticJointEnergy final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"elastic_joint_energy", "003 ex. 2c", "2R with elastic joints, vertical plane (gravity -z)",
            "models/elastic_joint_2r.xml", "plant",
            "2R robot with elastic joints (links q, motors theta, springs K (theta - q)) in a vertical plane under\n"
            "eq. (33): the motor torques make the total kinetic energy of links and motors (MuJoCo's own,\n"
            "mj_energyVel) decay as T_tot(0) exp(-beta t) while the motors move; below a motor speed of\n"
            "dls_speed the damped least-squares factor theta' / (|theta'|^2 + mu_eff^2) is used instead,\n"
            "mu_eff^2 = mu^2 (1 - |theta'|^2 / dls_speed^2). Eq. (33) keeps theta'' parallel to theta': the\n"
            "motors slow down along their first direction and, once the damped factor holds them near rest,\n"
            "the links swing on the springs and T_tot no longer decays. q0, qd0 = (q1, q2, theta1, theta2).",
            3.0, 1e-3, {0.3, -0.5, 0.4, -0.4}, {1, -1, 2, -2}, false, 1, /*grades_any_controller=*/true};
  }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::number("beta", 3, "1/s", "decay rate of the total kinetic energy").positive(),
        ParamSpec::number("mu", 1, "rad/s", "damping of the least-squares factor at zero motor speed").positive(),
        ParamSpec::number("dls_speed", 1, "rad/s", "motor speed |theta'| below which the damped factor is used (0: never)")
            .nonNegative(),
        ParamSpec::number("K", 100, "N m/rad", "stiffness of each elastic joint").positive(),
        ParamSpec::number("Mm", 0.05, "kg m^2", "inertia of each motor rotor about its axis").positive(),
    };
  }

  std::vector<Binding> bindings(const ParamSet&) const override {
    return {Binding::tendonStiffness("K", "spring1"), Binding::tendonStiffness("K", "spring2"),
            Binding::bodyInertia("Mm", "rotor1"), Binding::bodyInertia("Mm", "rotor2")};
  }

  Plan plan(const Setup& s) const override { return planWith<ElasticJointEnergyAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeElasticJointEnergy() { return std::make_unique<ElasticJointEnergy>(); }

}  // namespace robosim::scenarios
