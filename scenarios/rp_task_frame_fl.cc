// Scenario rp_task_frame_fl (seed 000 ex. 2): the RP robot on a horizontal plane tracks
// a linear rest-to-rest path under task-frame feedback linearization; the tangential
// and normal errors must follow their decoupled linear dynamics exactly.
#include <cmath>
#include <memory>
#include <optional>

#include "controllers/registry.h"
#include "controllers/task_frame_fl.h"
#include "scenarios/reference/rp_planar.h"
#include "scenarios/runner.h"
#include "sim/model_loader.h"
#include "sim/model_params.h"
#include "sim/model_terms.h"
#include "sim/second_order_response.h"
#include "sim/simulation.h"
#include "sim/trajectory.h"

namespace robosim::scenarios {
namespace {

namespace rp = reference::rp_planar;
using Eigen::Vector2d;
using Eigen::VectorXd;

class RpTaskFrameFL final : public Scenario {
 public:
  std::string name() const override { return "rp_task_frame_fl"; }
  std::string description() const override {
    return "RP planar robot (seed 000 ex. 2) tracking a linear rest-to-rest path from Pi to Pf in T seconds\n"
           "(bang-coast-bang or quintic timing law) under task-frame feedback linearization: the tangential\n"
           "and normal errors obey e'' + kd e' + kp e = 0, decoupled. Checks compare u(0), p(T/2) and the\n"
           "whole error history with the closed-form solution of those equations.";
  }
  double defaultDuration() const override { return 3.0; }

  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::text("model", "models/rp_planar.xml", "plant model file (MJCF .xml or URDF .urdf)"),
        ParamSpec::text("controller_model", "plant", "model for the controller's M, c, J terms; 'plant' = the plant's own"),
        ParamSpec::vector("q0", {0, 2}, "rad,m", "initial joint position (q1, q2)"),
        ParamSpec::vector("qd0", {0, 0}, "rad/s,m/s", "initial joint velocity"),
        ParamSpec::vector("Pi", {2, 3}, "m", "path start point"),
        ParamSpec::vector("Pf", {-2, 0}, "m", "path end point"),
        ParamSpec::number("T", 2, "s", "motion time").positive(),
        ParamSpec::number("V", 3, "m/s", "cruise speed (bang_coast_bang)").positive(),
        ParamSpec::choice("timing_law", "bang_coast_bang", {"bang_coast_bang", "quintic"}, "timing law on the path"),
        ParamSpec::number("kp_t", 4, "1/s^2", "tangential proportional gain"),
        ParamSpec::number("kd_t", 4, "1/s", "tangential derivative gain"),
        ParamSpec::number("kp_n", 16, "1/s^2", "normal proportional gain"),
        ParamSpec::number("kd_n", 8, "1/s", "normal derivative gain"),
        ParamSpec::number("m2", 10, "kg", "mass of link 2 (plant)").positive(),
        ParamSpec::number("dc2", 2.5, "m", "centre of mass of link 2, distance behind the end effector (plant)"),
        ParamSpec::number("I1", 20, "kg m^2", "inertia of link 1 about joint axis 1 (plant)").positive(),
        ParamSpec::number("I2", 20, "kg m^2", "barycentric inertia of link 2 about z (plant)").positive(),
        ParamSpec::choice("integrator", "rk4", {"rk4", "euler"}, "integrator"),
        ParamSpec::choice("timing", "continuous", {"continuous", "sampled"}, "control timing"),
        ParamSpec::number("control_period", 0.001, "s", "zero-order-hold period when timing=sampled").positive(),
    };
  }

  void setup(const ParamSet& p, const RunSettings& s) override {
    model_path_ = p.text("model");
    plant_ = sim::loadModel(model_path_);
    if (plant_->nq != 2 || plant_->nv != 2) {
      throw sim::ModelError("model '" + model_path_ + "' has nq=" + std::to_string(plant_->nq) +
                            "; rp_task_frame_fl needs the 2-dof RP robot");
    }
    phys_ = {p.number("m2"), p.number("dc2"), p.number("I1"), p.number("I2")};
    // The parameters rewrite the plant: link 2's com lies dc2 behind the end effector.
    sim::setBodyMass(plant_.get(), "link2", phys_.m2);
    sim::setBodyCom(plant_.get(), "link2", Eigen::Vector3d(-phys_.dc2, 0, 0));
    sim::setBodyInertia(plant_.get(), "link1", Eigen::Vector3d::Constant(phys_.I1));
    sim::setBodyInertia(plant_.get(), "link2", Eigen::Vector3d::Constant(phys_.I2));
    sim::finalizeParams(plant_.get());
    if (p.text("controller_model") != "plant") controller_model_ = sim::loadModel(p.text("controller_model"));

    q0_ = p.vector("q0");
    qd0_ = p.vector("qd0");
    Pi_ = p.vector("Pi");
    Pf_ = p.vector("Pf");
    T_ = p.number("T");
    V_ = p.number("V");
    const double L = (Pf_ - Pi_).norm();
    if (!(L > 0)) throw ParamError("Pi and Pf coincide: the path has zero length");
    if (p.text("timing_law") == "bang_coast_bang") {
      bcb_ = std::make_shared<sim::BangCoastBang>(L, V_, T_);
      law_ = bcb_;
    } else {
      law_ = std::make_shared<sim::Quintic>(L, T_);
    }
    path_ = std::make_shared<sim::LinearPath>(Pi_, Pf_, law_);
    R_ = rp::pathFrame(Pi_, Pf_);
    kp_ = Vector2d(p.number("kp_t"), p.number("kp_n"));
    kd_ = Vector2d(p.number("kd_t"), p.number("kd_n"));

    controllers::ControllerConfig cfg;
    cfg.values["task_axes"] = {0, 1};
    cfg.values["R"] = {R_(0, 0), R_(0, 1), R_(1, 0), R_(1, 1)};
    cfg.values["kp"] = {kp_[0], kp_[1]};
    cfg.values["kd"] = {kd_[0], kd_[1]};
    cfg.reference = path_;
    controller_ = controllers::makeController("task_frame_fl", cfg);

    opt_.dt_s = s.dt_s;
    opt_.integrator = p.text("integrator") == "rk4" ? sim::Integrator::kRK4 : sim::Integrator::kEuler;
    opt_.timing = p.text("timing") == "continuous" ? sim::ControlTiming::kContinuous : sim::ControlTiming::kSampled;
    opt_.control_period_s = p.number("control_period");
    sim_ = std::make_unique<sim::Simulation>(plant_.get(), controller_model_.get(), "ee", *controller_, opt_);
    sim_->setBreakpoints(path_->breakpoints());

    // Closed-form prediction of the task errors from the initial state.
    // The path starts at rest at Pi.
    const Vector2d e0 = R_.transpose() * (Pi_ - rp::position(q0_));
    const Vector2d ed0 = R_.transpose() * (-rp::jacobian(q0_) * qd0_);
    et_cf_.emplace(kp_[0], kd_[0], e0[0], ed0[0]);
    en_cf_.emplace(kp_[1], kd_[1], e0[1], ed0[1]);

    log_ = sim::Recorder({"t", "q1", "q2", "qd1", "qd2", "tau", "F", "px", "py", "pdx", "pdy", "ex", "ey", "et", "en",
                          "et_cf", "en_cf"});
    const int ee = mj_name2id(plant_.get(), mjOBJ_SITE, "ee");
    const int ee_body = mj_name2id(plant_.get(), mjOBJ_BODY, "ee");
    if (ee < 0 && ee_body < 0) throw sim::ModelError("model '" + model_path_ + "' has no site or body 'ee'");
    sim_->setStepHook([this, ee, ee_body](const mjModel*, const mjData* d, const controllers::Command& cmd) {
      const double* pw = ee >= 0 ? d->site_xpos + 3 * ee : d->xpos + 3 * ee_body;
      const Desired des = desired(d->time);
      const Vector2d p(pw[0], pw[1]);
      const Vector2d e = des.p - p;
      const Vector2d eR = R_.transpose() * e;
      log_.addRow({d->time, d->qpos[0], d->qpos[1], d->qvel[0], d->qvel[1], cmd.value[0], cmd.value[1], p.x(), p.y(),
                   des.p.x(), des.p.y(), e.x(), e.y(), eR.x(), eR.y(), et_cf_->value(d->time), en_cf_->value(d->time)});
    });
  }

  void simulate(const RunSettings& s) override {
    const long n = std::lround(s.duration_s / s.dt_s);
    log_.reserve(n + 1);
    sim_->reset(q0_, qd0_);
    for (long k = 0; k < n; ++k) sim_->step();
    sim_->finish();
  }

  const sim::Recorder& log() const override { return log_; }
  std::vector<std::string> qColumns() const override { return {"q1", "q2"}; }
  std::vector<std::string> qdColumns() const override { return {"qd1", "qd2"}; }
  std::string modelPath() const override { return model_path_; }
  std::string controllerName() const override { return "task_frame_fl"; }

  void evaluate(nlohmann::json& values, std::vector<Check>& checks) override {
    const size_t c_t = log_.column("t");
    const bool exact = opt_.integrator == sim::Integrator::kRK4 && opt_.timing == sim::ControlTiming::kContinuous &&
                       !controller_model_;
    // RK4 on the exactly linearized loop reproduces the closed form to round-off; Euler
    // and sampled control do not, and are held to a first-order error scale.
    const double tol_e = exact ? 1e-6 : 50 * opt_.dt_s;
    const std::string how = exact ? "" : " (tolerance widened: Euler, sampled control or a different controller model)";

    // u(0): the first command against eq. (8) in closed form.
    const Vector2d u0(log_.at(0, log_.column("tau")), log_.at(0, log_.column("F")));
    // At t = 0 the path starts at rest at Pi with sigma_ddot(0) = A (bang-coast-bang) or 0 (quintic).
    const double L = (Pf_ - Pi_).norm();
    const Vector2d ad0 = bcb_ ? Vector2d(rp::bangCoastBangAcceleration(L, V_, T_) * (Pf_ - Pi_) / L) : Vector2d::Zero();
    const Vector2d u0_cf = rp::taskFrameFLCommand(phys_, q0_, qd0_, R_, kp_, kd_, Pi_, Vector2d::Zero(), ad0);
    values["u0"] = {u0[0], u0[1]};
    checks.push_back(Check::near("u0", u0_cf, u0, 1e-9 * (1 + u0_cf.norm()),
                                 "closed form: seed 000 ex2 eq. (8) at t = 0 with M, c, J, Jdot*qd of the RP Lagrangian"));

    // The plant's inertia at q0 (MuJoCo) against the closed form with the set parameters.
    sim::ModelTerms terms(plant_.get(), "ee");
    terms.evaluate(q0_, qd0_);
    const Eigen::Matrix2d M_cf = rp::inertia(phys_, q0_);
    checks.push_back(Check::near("M_q0", Eigen::Map<const VectorXd>(M_cf.data(), 4),
                                 Eigen::Map<const VectorXd>(terms.M().data(), 4), 1e-9 * (1 + M_cf.norm()),
                                 "closed form M = diag(I1 + I2 + m2 (q2 - dc2)^2, m2) vs MuJoCo mj_fullM of the plant"));

    // Half time: the logged row nearest T/2 (exactly T/2 when dt divides it).
    const double t_half = T_ / 2;
    const double t_end = log_.at(log_.rows() - 1, c_t);
    if (t_half <= t_end + 1e-12) {
      size_t r = std::min(log_.rows() - 1, static_cast<size_t>(std::lround(t_half / opt_.dt_s)));
      const double t = log_.at(r, c_t);
      const Vector2d p(log_.at(r, log_.column("px")), log_.at(r, log_.column("py")));
      const Vector2d eR(log_.at(r, log_.column("et")), log_.at(r, log_.column("en")));
      const Vector2d eR_cf(et_cf_->value(t), en_cf_->value(t));
      const Vector2d p_cf = desired(t).p - R_ * eR_cf;
      values["t_half"] = t;
      values["p_half"] = {p[0], p[1]};
      values["e_task_half"] = {eR[0], eR[1]};
      checks.push_back(Check::near("p_half", p_cf, p, tol_e,
                                   "p_d(T/2) - R e(T/2), e from the closed-form solution of eq. (6) (" +
                                       std::string(et_cf_->regimeName()) + " tangent, " + en_cf_->regimeName() +
                                       " normal)" + how));
      checks.push_back(Check::near("e_task_half", eR_cf, eR, tol_e, "closed-form solution of eq. (6) at T/2" + how));
    } else {
      values["p_half"] = nullptr;
      values["e_task_half"] = nullptr;
    }

    double dev = 0;
    for (size_t r = 0; r < log_.rows(); ++r) {
      const double t = log_.at(r, c_t);
      dev = std::max({dev, std::abs(log_.at(r, log_.column("et")) - et_cf_->value(t)),
                      std::abs(log_.at(r, log_.column("en")) - en_cf_->value(t))});
    }
    values["e_task_max_dev"] = dev;
    checks.push_back(Check::near("e_task_max_dev", 0.0, dev, tol_e,
                                 "max over the run of |simulated e_t, e_n - closed form of eq. (6)|" + how));

    // The path generator itself: end point reached, at rest.
    VectorXd x(2), xd(2), xdd(2);
    path_->evaluate(T_, x, xd, xdd);
    VectorXd end_state(4), end_expected(4);
    end_state << x, xd;
    end_expected << Pf_, Vector2d::Zero();
    checks.push_back(Check::near("pd_T", end_expected, end_state, 1e-12, "rest at Pf at t = T"));

    if (bcb_) {
      const double A_cf = rp::bangCoastBangAcceleration(L, V_, T_);
      const double Ts_cf = V_ / A_cf;
      values["A"] = bcb_->acceleration();
      values["Ts"] = bcb_->rampTime();
      // The generator's acceleration by a central second difference inside the ramp, and
      // its ramp end as the first time its speed reaches V (bisection).
      const double tm = Ts_cf / 2, h = Ts_cf / 100;
      double s0, s1, s2, sd, sdd;
      law_->evaluate(tm - h, s0, sd, sdd);
      law_->evaluate(tm, s1, sd, sdd);
      law_->evaluate(tm + h, s2, sd, sdd);
      const double A_fd = (s2 - 2 * s1 + s0) / (h * h);
      double lo = 0, hi = T_ / 2;
      for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        law_->evaluate(mid, s0, sd, sdd);
        (sd < V_ * (1 - 1e-15) ? lo : hi) = mid;
      }
      checks.push_back(Check::near("A", A_cf, A_fd, 1e-6 * A_cf,
                                   "A = V^2 / (T V - L) vs second difference of the generated sigma(t)"));
      checks.push_back(Check::near("Ts", Ts_cf, hi, 1e-9, "Ts = V / A vs first time the generated speed reaches V"));
    } else {
      values["A"] = nullptr;
      values["Ts"] = nullptr;
    }
  }

  Visuals visuals() const override {
    Visuals v;
    v.model = plant_.get();
    render::Polyline path;
    path.points_W = {Eigen::Vector3d(Pi_[0], Pi_[1], 0), Eigen::Vector3d(Pf_[0], Pf_[1], 0)};
    path.rgba = {0.1f, 0.65f, 0.2f, 1.0f};
    path.width_m = 0.03;
    v.static_lines.push_back(path);
    v.trace_columns = {"px", "py", ""};
    v.hud = {{"e_t [m]", "et"}, {"e_n [m]", "en"}};
    v.frame_points = {Eigen::Vector3d(Pi_[0], Pi_[1], 0), Eigen::Vector3d(Pf_[0], Pf_[1], 0), Eigen::Vector3d::Zero()};
    v.top_down = true;
    v.plots = {
        {"task_error.png", "Task-frame errors (seed 000 Fig. 4 left)", "error [m]",
         {{"e_t", "et", false, 0}, {"e_n", "en", false, 1}, {"e_t closed form", "et_cf", true, 2}, {"e_n closed form", "en_cf", true, 3}}},
        {"cartesian_error.png", "Cartesian errors (Fig. 4 centre)", "error [m]", {{"e_x", "ex"}, {"e_y", "ey"}}},
        {"position.png", "End-effector position (Fig. 4 right)", "position [m]",
         {{"p_x", "px", false, 0}, {"p_y", "py", false, 1}, {"p_d,x", "pdx", true, 0}, {"p_d,y", "pdy", true, 1}}},
        {"command.png", "Generalized force u = (tau, F)", "tau [N m], F [N]", {{"tau", "tau"}, {"F", "F"}}},
    };
    return v;
  }

 private:
  struct Desired {
    Vector2d p, v, a;
  };
  Desired desired(double t) const {
    VectorXd x(2), xd(2), xdd(2);
    path_->evaluate(t, x, xd, xdd);
    return {x, xd, xdd};
  }

  std::string model_path_;
  sim::ModelPtr plant_, controller_model_;
  rp::Params phys_{};
  VectorXd q0_, qd0_, Pi_, Pf_;
  double T_ = 0, V_ = 0;
  std::shared_ptr<sim::BangCoastBang> bcb_;
  std::shared_ptr<const sim::TimingLaw> law_;
  std::shared_ptr<sim::LinearPath> path_;
  Eigen::Matrix2d R_;
  Vector2d kp_, kd_;
  std::unique_ptr<controllers::Controller> controller_;
  sim::SimulationOptions opt_;
  std::unique_ptr<sim::Simulation> sim_;
  std::optional<sim::SecondOrderResponse> et_cf_, en_cf_;
  sim::Recorder log_{{}};
};

}  // namespace
}  // namespace robosim::scenarios

int main(int argc, char** argv) {
  robosim::scenarios::RpTaskFrameFL scenario;
  return robosim::scenarios::runScenario(scenario, argc, argv);
}
