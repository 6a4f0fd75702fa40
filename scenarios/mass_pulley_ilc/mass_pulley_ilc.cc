// Scenario mass_pulley_ilc (seed 000 ex. 3, learning part): PD with a feedforward learned over
// trials, v_i = v_{i-1} + KP (theta_d - theta_i), each trial restarting from the same state, on
// the rigid cable or (cable=elastic) the elastic one, whose load side is passive. The seed claims
// convergence in two iterations; the simulation and the closed-form response of each finite
// trial decide it.
#include <cmath>
#include <cstdio>

#include "core/joint_references.h"
#include "core/task_frame.h"
#include "core/trajectory.h"
#include "core/joint_references.h"
#include "scenarios/catalog.h"
#include "scenarios/reference/linear_system.h"
#include "scenarios/reference/mass_pulley.h"
#include "scenarios/mass_pulley_common.h"

namespace robosim::scenarios {
namespace {

namespace mp = reference::mass_pulley;
using Eigen::VectorXd;

// One plan of the exercise: what plan() read and derived, which its checks and pictures use.
class MassPulleyIlcAssessment final : public Assessment {
 public:
  Plan make(const std::shared_ptr<const MassPulleyIlcAssessment>& self, const Setup& s) {
    const ParamSet& p = s.params;
    elastic_ = p.text("cable") == "elastic";
    s.requireJoints({{"theta", mjJNT_SLIDE}, {elastic_ ? "q" : "drop", mjJNT_SLIDE}});
    plant_ = {p.number("B"), p.number("M"), p.number("g0"), elastic_ ? p.number("K") : 0};
    KP_ = p.number("KP");
    KD_ = p.number("KD");
    theta_d_ = p.number("theta_d");
    tol_ = p.number("converge_tol");
    if (tol_ < 1e-12 * (1 + std::abs(theta_d_))) {
      char msg[160];
      std::snprintf(msg, sizeof(msg), "parameter 'converge_tol' must be >= 1e-12 (1 + |theta_d|) m, the round-off of theta, got %g", tol_);
      throw ParamError(msg);
    }
    trials_ = static_cast<int>(p.number("iterations"));
    if (trials_ != p.number("iterations") || trials_ > 1000) {
      char msg[120];
      std::snprintf(msg, sizeof(msg), "parameter 'iterations' must be a whole number 1..1000, got %g", p.number("iterations"));
      throw ParamError(msg);
    }
    duration_ = s.duration_s;
    const VectorXd q0 = p.vector("q0"), qd0 = p.vector("qd0");
    if (elastic_) {
      x0_ = Eigen::Vector4d(q0[0], q0[1], qd0[0], qd0[1]);
    } else {
      if (q0[1] != q0[0] || qd0[1] != qd0[0]) throw ParamError("the rigid cable needs drop = theta: q0 and qd0 must have equal entries");
      x0_ = Eigen::Vector2d(q0[0], qd0[0]);
    }

    cf_ = mp::ilcTrials(plant_, KP_, KD_, KP_, theta_d_, duration_, x0_, trials_);

    Plan plan;
    plan.task.joints = {"theta"};
    plan.task.joint_reference = std::make_shared<core::ConstantReference>(VectorXd::Constant(1, theta_d_));
    plan.controller = {"pd_iterative_feedforward"};
    plan.controller.set("kp", KP_).set("kd", KD_);
    plan.trials = trials_;
    plan.actuated_joints = {"theta"};
    plan.traced = {"B", "M"};
    plan.derived = {{"theta_cf", "m", [self](const Run& r) {
                       // Trial after trial (the log's order), each along its own times with its own loop.
                       std::vector<double> theta;
                       theta.reserve(r.log().rows());
                       for (int i = 0; i < r.trials(); ++i) {
                         const mp::LinearLoop L = self->trialLoop(i);
                         const Eigen::MatrixXd X = reference::affineResponses(L.A, L.b, self->x0_, r.series("t", i));
                         theta.insert(theta.end(), X.row(0).begin(), X.row(0).end());
                       }
                       return theta;
                     }}};
    plan.reads = {"u_theta"};  // the commands
    plan.own_law_reads = {{"v_theta", "the feedforward learned over the trials [N] (the law's memory)"}};
    plan.own_law_checks = {"theta_iter", "v_iter", "iterations_to_converge", "steady_state_iterations"};
    return plan;
  }

  // Any law's: where each trial ends, and the cable's tension.
  void evaluate(const Run& run, Report& r) const override {
    const VectorXd theta = trialEnds(run);
    r.value("theta_iter", theta);
    r.value("v_iter", nullptr);  // the ILC's own (evaluateOwnLaw)
    const int n_sim = firstConverged(theta);
    // 0: no trial within converge_tol (null in values).
    r.value("iterations_to_converge", n_sim > 0 ? nlohmann::json(n_sim) : nlohmann::json(nullptr));
    cableNotes(run, r);
  }

  VectorXd trialEnds(const Run& run) const {
    VectorXd theta(trials_);
    for (int i = 0; i < trials_; ++i) theta[i] = run.lastOf(i)["theta"];
    return theta;
  }

  // The ILC's own: the feedforward it learned, against the closed-form sequence of the finite trials.
  void evaluateOwnLaw(const Run& run, Report& r) const override {
    const mp::IlcSequence& cf = cf_;
    const mp::IlcSequence ideal = mp::ilcSteadyStates(plant_, KP_, KP_, theta_d_, trials_);
    const VectorXd theta = trialEnds(run);
    VectorXd v(trials_);
    for (int i = 0; i < trials_; ++i) {
      // v_i is the feedforward of trial i + 1; the last one is never applied, so it follows from the
      // update with the simulated theta_N.
      v[i] = i + 1 < trials_ ? run.first(i + 1)["v_theta"] : run.lastOf(i)["v_theta"] + KP_ * (theta_d_ - theta[i]);
    }
    r.value("v_iter", v);
    const int n_sim = firstConverged(theta), n_cf = firstConverged(Eigen::Map<const VectorXd>(cf.theta.data(), trials_));
    const int n_ideal = firstConverged(Eigen::Map<const VectorXd>(ideal.theta.data(), trials_));
    r.value("iterations_ideal", n_ideal > 0 ? nlohmann::json(n_ideal) : nlohmann::json(nullptr));
    r.value("theta_iter_ideal", Eigen::Map<const VectorXd>(ideal.theta.data(), trials_).eval());

    const RigidCableTolerance cable = rigidCableTolerance(run);
    const auto ends = [this](const Run& x) {
      VectorXd th(trials_);
      for (int i = 0; i < trials_; ++i) th[i] = x.lastOf(i)["theta"];
      return th;
    };
    const Run::Tolerance tol = run.tolerance(ends, cable.tol + 1e-9 * (1 + std::abs(theta_d_)));
    const VectorXd theta_cf = Eigen::Map<const VectorXd>(cf.theta.data(), trials_);
    r.check("theta_iter", theta_cf, theta, tol.tol,
            "closed-form end of each finite trial (matrix exponential of the linear loop, v updated between trials); " +
                cable.how + "; " + tol.how);
    r.check("v_iter", Eigen::Map<const VectorXd>(cf.v.data(), trials_), v, KP_ * tol.tol * trials_,
            "the same closed form, v_i = v_{i-1} + KP (theta_d - theta_i)");
    r.check("iterations_to_converge", n_cf, n_sim, 0,
            "first trial with |theta_i - theta_d| <= converge_tol in the closed-form sequence of the finite trials (0: "
            "none)");
    // The seed's argument assumes every trial ends at its steady state; it applies where the closed
    // form says the trials settle to within converge_tol.
    const double unsettled = (theta_cf - Eigen::Map<const VectorXd>(ideal.theta.data(), trials_)).cwiseAbs().maxCoeff();
    r.value("seed_claim_two_iterations", n_sim == 2);
    if (unsettled <= tol_) {
      r.check("steady_state_iterations", n_ideal, n_sim, 0,
              "the seed's steady-state argument: theta_i = theta_d + (v_{i-1} + M g0) / KP gives theta_2 = theta_d (two "
              "iterations) for any gains; the simulated trials decide it");
    } else {
      char why[200];
      std::snprintf(why, sizeof(why),
                    "trials of %g s end up to %.3g m away from their steady states (more than converge_tol): the "
                    "seed's steady-state argument does not apply",
                    duration_, unsettled);
      r.notApplicable("steady_state_iterations", why);
    }
  }

  // The cable's tension from the logged state, for any law: a note where it pushes.
  void cableNotes(const Run& run, Report& r) const {
    if (!elastic_) {
      const double tension = minCableTension(run, plant_.M, plant_.g0);
      r.value("min_cable_tension", tension);
      if (tension < 0) {
        r.note("the rigid cable pushes the hanging mass (tension down to " + core::shortNumber(tension) +
               " N): the exercise's cable is bilateral; a real one would go slack");
      }
    } else {
      // The elastic cable's tension K (q - theta) from the logged state: a spring that pushes too.
      const auto q = run.series("q"), theta = run.series("theta");
      double tension = INFINITY;
      size_t compressed = 0;
      for (size_t k = 0; k < q.size(); ++k) {
        const double T = plant_.K * (q[k] - theta[k]);
        tension = std::min(tension, T);
        compressed += T < 0;
      }
      r.value("min_cable_tension", tension);
      if (tension < 0) {
        r.note("the elastic cable is compressed (tension K (q - theta) down to " + core::shortNumber(tension) + " N in " +
               std::to_string(compressed) + " of " + std::to_string(q.size()) +
               " rows): the model's spring pushes as well as pulls; a real cable would go slack");
      }
    }
  }

  // Another law learns no feedforward and has no closed-form trial sequence: it is graded on what the
  // exercise asks of any law — the last trial ends at theta_d, within converge_tol.
  void evaluateAnotherLaw(const Run& run, Report& r) const override {
    const VectorXd theta = trialEnds(run);
    r.check("reaches_theta_d", 0.0, std::max(0.0, std::abs(theta[trials_ - 1] - theta_d_) - tol_), 0,
            "|theta - theta_d| at the end of the last trial within converge_tol (check value: the excess, 0 when met)");
  }

  Visuals visuals(const Run& run) const override {
    if (!run.exerciseController()) {
      Visuals v = massPulleyScene(theta_d_, {{"theta [m]", "theta"}, {"F [N]", "u_theta"}});
      v.keep_in_view = {"B", "M"};
      v.plots = {
          {"theta_trials.png", "theta(t) in each trial (" + run.controllerName() + ")", "theta [m]",
           {{"trial", "theta", kMeasured, -1, true}, {"theta_d", "", kDesired, 5, false, {0.0, duration_}, {theta_d_, theta_d_}}}},
          {"force.png", "Force on B (" + run.controllerName() + ")", "F [N]", {{"F", "u_theta", kMeasured, 0}},
           "t (trials one after another) [s]"},
      };
      return v;
    }
    Visuals v = massPulleyScene(theta_d_, {{"theta [m]", "theta"}, {"v [N]", "v_theta"}, {"F [N]", "u_theta"}});
    v.keep_in_view = {"B", "M"};
    // The end of each trial: the simulated theta_i against the closed form of the finite trials.
    std::vector<double> trial, sim_gap, cf_gap;
    for (int i = 0; i < trials_ && i < static_cast<int>(cf_.theta.size()); ++i) {
      if (run.rowsOf(i).first == run.rowsOf(i).second) break;
      trial.push_back(i + 1);
      // Floored at the round-off of theta, so that a trial ending exactly at theta_d stays on the log scale.
      const double floor = 1e-16 * (1 + std::abs(theta_d_));
      sim_gap.push_back(std::max(std::abs(run.lastOf(i)["theta"] - theta_d_), floor));
      cf_gap.push_back(std::max(std::abs(cf_.theta[i] - theta_d_), floor));
    }
    v.plots = {
        {"theta_trials.png", "theta(t) in each trial (seed 000 ex. 3, ILC)", "theta [m]",
         {{"trial", "theta", kMeasured, -1, true}, {"theta_d", "", kDesired, 5, false, {0.0, duration_}, {theta_d_, theta_d_}}}},
        {"theta_trials_closed_form.png", "theta(t) per trial: simulated and closed form", "theta [m]",
         {{"simulated", "theta", kMeasured, -1, true}, {"closed form", "theta_cf", kClosedForm, -1, true}}},
        {"trial_ends.png", "|theta_i - theta_d| at the end of each trial (log scale, floored at round-off)", "|theta_i - theta_d| [m]",
         {{"simulated", "", kMeasured, 0, false, trial, sim_gap}, {"closed form", "", kClosedForm, 1, false, trial, cf_gap}},
         "trial i", true},
        {"force.png", "Force on B and the learned feedforward", "F [N]",
         {{"F", "u_theta", kMeasured, 0}, {"v", "v_theta", kDesired, 1}}, "t (trials one after another) [s]"},
    };
    return v;
  }

 private:
  // The closed loop of a trial: the PD with the feedforward v learned in the trials before it (the
  // closed-form sequence).
  mp::LinearLoop trialLoop(int trial) const {
    const double v = trial == 0 ? 0.0 : cf_.v[trial - 1];
    return mp::pdFeedforward(plant_, KP_, KD_, theta_d_, v);
  }
  int firstConverged(const VectorXd& theta) const {
    for (Eigen::Index i = 0; i < theta.size(); ++i) {
      if (std::abs(theta[i] - theta_d_) <= tol_) return static_cast<int>(i) + 1;
    }
    return 0;
  }

  bool elastic_ = false;
  mp::Plant plant_;
  double KP_ = 0, KD_ = 0, theta_d_ = 0, tol_ = 0, duration_ = 0;
  int trials_ = 1;
  VectorXd x0_;
  mp::IlcSequence cf_;  // closed-form theta_i, v_i of the finite trials
};

class MassPulleyIlc final : public Scenario {
 public:
  ScenarioInfo info() const override {
    return {"mass_pulley_ilc", "000 ex. 3", "mass-pulley, rigid or elastic cable", "models/mass_pulley_rigid.xml",
            "plant",
            "Mass B pulled over a pulley by a hanging mass M under F = KP e - KD theta' + v_{i-1}, v_i = v_{i-1} + KP e_i\n"
            "at the end of trial i (each restarts from q0; --duration is one trial); cable=elastic: the load side passive.",
            5.0, 1e-3, {0, 0}, {0, 0}, false, 1, /*grades_any_controller=*/true};
  }

  // The exercise's data: the cable model, the masses, the set point, the PD gains and the trials.
  std::vector<ParamSpec> params() const override {
    return {
        ParamSpec::choice("cable", "rigid", {"rigid", "elastic"}, "cable model (models/mass_pulley_<cable>.xml)"),
        ParamSpec::number("B", 2, "kg", "driven mass on the table").positive(),
        ParamSpec::number("M", 1, "kg", "hanging mass").positive(),
        ParamSpec::number("g0", 9.81, "m/s^2", "gravity").nonNegative(),
        ParamSpec::number("K", 200, "N/m", "stiffness of the elastic cable").positive(),
        ParamSpec::number("theta_d", 0.5, "m", "set point of theta"),
        ParamSpec::number("KP", 50, "N/m", "proportional gain, also the learning gain").positive(),
        ParamSpec::number("KD", 20, "N s/m", "derivative gain").positive(),
        ParamSpec::number("iterations", 4, "", "number of trials").positive(),
        ParamSpec::number("converge_tol", 1e-5, "m", "|theta_i - theta_d| below which a trial counts as converged")
            .positive(),
    };
  }

  std::vector<Binding> bindings(const ParamSet& p) const override {
    std::vector<Binding> b = {Binding::bodyMass("B", "B"), Binding::bodyMass("M", "M"), Binding::gravity("g0")};
    if (p.text("cable") == "elastic") b.push_back(Binding::tendonStiffness("K", "stretch"));
    return b;
  }

  std::string defaultModel(const ParamSet& p) const override {
    return p.text("cable") == "elastic" ? "models/mass_pulley_elastic.xml" : info().model;
  }

  Plan plan(const Setup& s) const override { return planWith<MassPulleyIlcAssessment>(s); }
};

}  // namespace

std::unique_ptr<Scenario> makeMassPulleyIlc() { return std::make_unique<MassPulleyIlc>(); }

}  // namespace robosim::scenarios
