#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <mutex>

namespace robosim::sim {

using controllers::CommandKind;

namespace {
// mjcb_control is one process-wide pointer: dispatch to the simulation stepping on
// this thread, so parallel runs on other threads stay correct.
thread_local Simulation* tl_current = nullptr;

void dispatchControl(const mjModel* m, mjData* d) {
  if (tl_current) tl_current->onControl(m, d);
}

struct CurrentGuard {
  explicit CurrentGuard(Simulation* s) : prev(tl_current) { tl_current = s; }
  ~CurrentGuard() { tl_current = prev; }
  Simulation* prev;
};

int badStateWarnings(const mjData* d) {
  return d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADQVEL].number +
         d->warning[mjWARN_BADQPOS].number;
}
}  // namespace

Simulation::Simulation(mjModel* plant, const mjModel* controller_model, const std::string& point,
                       controllers::Controller& controller, const SimulationOptions& options)
    : m_(plant),
      d_(mj_makeData(plant)),
      cm_(controller_model ? controller_model : plant),
      shared_terms_(cm_ == plant),
      controller_(controller),
      opt_(options) {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_control = dispatchControl; });
  if (!(opt_.dt_s > 0) || !std::isfinite(opt_.dt_s)) throw std::invalid_argument("dt must be > 0");
  if (cm_->nv != m_->nv || cm_->nq != m_->nq) {
    throw ModelError("controller model has nq=" + std::to_string(cm_->nq) + ", nv=" + std::to_string(cm_->nv) +
                     " but the plant has nq=" + std::to_string(m_->nq) + ", nv=" + std::to_string(m_->nv));
  }
  m_->opt.timestep = opt_.dt_s;
  m_->opt.integrator = opt_.integrator == Integrator::kRK4 ? mjINT_RK4 : mjINT_EULER;
  terms_ = std::make_unique<ModelTerms>(cm_, point);
  plant_terms_ = std::make_unique<ModelTerms>(m_, point);
  const double period = opt_.control_period_s > 0 ? opt_.control_period_s : opt_.dt_s;
  steps_per_sample_ = std::max(1L, std::lround(period / opt_.dt_s));
  if (opt_.timing == ControlTiming::kSampled &&
      std::abs(steps_per_sample_ * opt_.dt_s - period) > 1e-9 * std::max(period, opt_.dt_s)) {
    throw std::invalid_argument("control_period (" + std::to_string(period) + " s) must be a whole multiple of dt (" +
                                std::to_string(opt_.dt_s) + " s)");
  }
  obs_.q.setZero(m_->nq);
  obs_.qd.setZero(m_->nv);
  obs_.terms = terms_.get();
  cmd_.kind = controller_.commandKind();
  cmd_.value.setZero(m_->nv);
  tau_.setZero(m_->nv);
  servo_acc_.setZero(m_->nv);
  for (auto& k : k_) k.setZero(m_->nv);
  q_stage_.setZero(m_->nq);
  mapMotorActuators();
}

void Simulation::mapMotorActuators() {
  if (m_->nu == 0) return;
  std::vector<int> act(m_->nv, -1);
  std::vector<double> scale(m_->nv, 0);
  for (int a = 0; a < m_->nu; ++a) {
    const bool motor = m_->actuator_trntype[a] == mjTRN_JOINT && m_->actuator_dyntype[a] == mjDYN_NONE &&
                       m_->actuator_gaintype[a] == mjGAIN_FIXED && m_->actuator_biastype[a] == mjBIAS_NONE;
    const int joint = m_->actuator_trnid[2 * a];
    const int type = joint >= 0 ? m_->jnt_type[joint] : -1;
    const double k = m_->actuator_gainprm[mjNGAIN * a] * m_->actuator_gear[6 * a];
    if (!motor || (type != mjJNT_HINGE && type != mjJNT_SLIDE) || k == 0) return;  // not plain motors
    const int dof = m_->jnt_dofadr[joint];
    if (act[dof] >= 0) return;  // two actuators on one dof: ambiguous
    act[dof] = a;
    scale[dof] = k;
  }
  for (int i = 0; i < m_->nv; ++i) {
    if (act[i] < 0) return;  // a dof without a motor: use qfrc_applied for all
  }
  dof_actuator_ = std::move(act);
  dof_torque_per_ctrl_ = std::move(scale);
}

Simulation::~Simulation() = default;

void Simulation::reset(const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0) {
  if (q0.size() != m_->nq || qd0.size() != m_->nv) {
    throw std::invalid_argument("initial state has |q0| = " + std::to_string(q0.size()) + ", |qd0| = " +
                                std::to_string(qd0.size()) + "; the model needs " + std::to_string(m_->nq) +
                                " and " + std::to_string(m_->nv));
  }
  mj_resetData(m_, d_.get());
  for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = q0[i];
  for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = qd0[i];
  mj_fwdPosition(m_, d_.get());
  mj_fwdVelocity(m_, d_.get());
  obs_.t = 0;
  obs_.q = q0;
  obs_.qd = qd0;
  if (shared_terms_) terms_->extract(d_.get()); else terms_->evaluate(obs_.q, obs_.qd);
  controller_.reset(obs_);
  cmd_.kind = controller_.commandKind();
  cmd_.value.setZero();
  cmd_.failure = nullptr;
  steps_ = 0;
  sample_due_ = true;
  failure_.clear();
}

void Simulation::evaluateController(mjData* d) {
  obs_.t = d->time;
  if (stage_ == 4 && opt_.integrator == Integrator::kRK4 && !std::isnan(last_stage_time_)) obs_.t = last_stage_time_;
  for (int i = 0; i < m_->nq; ++i) obs_.q[i] = d->qpos[i];
  for (int i = 0; i < m_->nv; ++i) obs_.qd[i] = d->qvel[i];
  if (shared_terms_) {
    terms_->extract(d);
  } else {
    terms_->evaluate(obs_.q, obs_.qd);
  }
  controller_.compute(obs_, cmd_);
  if (cmd_.failure && failure_.empty()) {
    failure_ = std::string("controller '") + controller_.name() + "' failed at t = " + std::to_string(d->time) +
               " s: " + cmd_.failure;
  }
  for (int i = 0; i < m_->nv; ++i) {
    if (!std::isfinite(cmd_.value[i]) && failure_.empty()) {
      failure_ = "controller '" + controller_.name() + "' produced a non-finite command at t = " +
                 std::to_string(d->time) + " s";
    }
  }
  if (!failure_.empty()) cmd_.value.setZero();
}

void Simulation::applyTorque(mjData* d) {
  if (cmd_.kind == CommandKind::kTorque) {
    if (!dof_actuator_.empty()) {
      // Through the motors, so their ctrlrange (saturation) applies as on the real robot.
      for (int i = 0; i < m_->nv; ++i) d->ctrl[dof_actuator_[i]] = cmd_.value[i] / dof_torque_per_ctrl_[i];
      return;
    }
    for (int i = 0; i < m_->nv; ++i) d->qfrc_applied[i] = cmd_.value[i];
    return;
  }
  // Velocity servo: computed-torque inner loop on the plant's full dynamic model.
  plant_terms_->extract(d);
  for (int i = 0; i < m_->nv; ++i) servo_acc_[i] = opt_.servo_gain_per_s * (cmd_.value[i] - d->qvel[i]);
  tau_.noalias() = plant_terms_->M() * servo_acc_;
  tau_ += plant_terms_->bias();
  for (int i = 0; i < m_->nv; ++i) d->qfrc_applied[i] = tau_[i];
}

void Simulation::onControl(const mjModel* m, mjData* d) {
  if (m != m_ || d != d_.get()) return;
  // No exception may cross MuJoCo's C frames: record it and stop after the step.
  try {
    const bool first = at_step_start_;
    at_step_start_ = false;
    ++stage_;
    if (opt_.timing == ControlTiming::kContinuous || (first && sample_due_)) evaluateController(d);
    if (first && hook_) hook_(m_, d, cmd_);
    applyTorque(d);
  } catch (const std::exception& e) {
    if (failure_.empty()) failure_ = e.what();
    for (int i = 0; i < m_->nv; ++i) d->qfrc_applied[i] = 0;
  }
}

void Simulation::evaluateAtKinematicState(double t, const mjtNum* q) {
  mjData* d = d_.get();
  d->time = t;
  for (int i = 0; i < m_->nq; ++i) d->qpos[i] = q[i];
  mj_fwdPosition(m_, d);
  mj_fwdVelocity(m_, d);
  evaluateController(d);
}

void Simulation::stepIdealVelocity() {
  mjData* d = d_.get();
  const double h = opt_.dt_s, t0 = d->time;
  const bool continuous_rk4 = opt_.timing == ControlTiming::kContinuous && opt_.integrator == Integrator::kRK4;
  for (int i = 0; i < m_->nq; ++i) q_stage_[i] = d->qpos[i];
  const Eigen::VectorXd& q0 = q_stage_;

  if (opt_.timing == ControlTiming::kContinuous || sample_due_) {
    evaluateAtKinematicState(t0, q0.data());
  } else {
    mj_fwdPosition(m_, d);
    mj_fwdVelocity(m_, d);
  }
  if (hook_) hook_(m_, d, cmd_);
  k_[0] = cmd_.value;

  if (continuous_rk4) {
    // Classical RK4 on qdot = u(t, q); qpos is reset to q0 before each stage.
    static const double c[3] = {0.5, 0.5, 1.0};
    for (int s = 1; s < 4; ++s) {
      for (int i = 0; i < m_->nq; ++i) d->qpos[i] = q0[i];
      mj_integratePos(m_, d->qpos, k_[s - 1].data(), c[s - 1] * h);
      evaluateAtKinematicState(t0 + c[s - 1] * h, d->qpos);
      k_[s] = cmd_.value;
    }
    k_[0] = (k_[0] + 2 * k_[1] + 2 * k_[2] + k_[3]) / 6;
  }
  for (int i = 0; i < m_->nq; ++i) d->qpos[i] = q0[i];
  mj_integratePos(m_, d->qpos, k_[0].data(), h);
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = k_[0][i];
  d->time = t0 + h;
}

void Simulation::setBreakpoints(std::vector<double> times_s) {
  std::sort(times_s.begin(), times_s.end());
  breakpoints_ = std::move(times_s);
}

double Simulation::breakpointNear(double t) const {
  for (double b : breakpoints_) {
    if (std::abs(b - t) <= 1e-9 * opt_.dt_s) return b;
  }
  return NAN;
}

void Simulation::stepDynamics() {
  mjData* d = d_.get();
  const double h = opt_.dt_s, t0 = d->time, t1 = t0 + h;
  // Sub-step boundaries strictly inside (t0, t1); sampled control holds, so no split.
  double ends[9];
  int nends = 0;
  if (opt_.timing == ControlTiming::kContinuous) {
    for (double b : breakpoints_) {
      if (b > t0 + 1e-9 * h && b < t1 - 1e-9 * h && nends < 8) ends[nends++] = b;
    }
  }
  ends[nends++] = t1;
  at_step_start_ = true;
  double start = t0;
  for (int i = 0; i < nends; ++i) {
    const double end = ends[i];
    stage_ = 0;
    // A stage at a breakpoint that ends the interval must see the left limit of the
    // reference; every evaluation at the interval's start sees the right limit.
    const double b = opt_.timing == ControlTiming::kContinuous ? breakpointNear(end) : NAN;
    last_stage_time_ = std::isnan(b) ? NAN : std::nextafter(b, -INFINITY);
    m_->opt.timestep = end - start;
    mj_step(m_, d);
    d->time = end;
    start = end;
  }
  m_->opt.timestep = h;
  last_stage_time_ = NAN;
  at_step_start_ = false;
}

void Simulation::step() {
  if (!failure_.empty()) throw SimulationError(failure_);
  CurrentGuard guard(this);
  sample_due_ = opt_.timing == ControlTiming::kContinuous || steps_ % steps_per_sample_ == 0;
  warnings_at_start_ = badStateWarnings(d_.get());
  if (controller_.commandKind() == CommandKind::kJointVelocity && opt_.velocity == VelocityRealization::kIdeal) {
    stepIdealVelocity();
  } else {
    stepDynamics();
  }
  ++steps_;
  // Time on the exact grid (no drift over long runs), snapped onto a breakpoint it meets.
  d_->time = steps_ * opt_.dt_s;
  const double b = breakpointNear(d_->time);
  if (!std::isnan(b)) d_->time = b;
  checkHealth();
}

void Simulation::finish() {
  CurrentGuard guard(this);
  sample_due_ = opt_.timing == ControlTiming::kContinuous || steps_ % steps_per_sample_ == 0;
  if (controller_.commandKind() == CommandKind::kJointVelocity && opt_.velocity == VelocityRealization::kIdeal) {
    if (sample_due_) evaluateAtKinematicState(d_->time, d_->qpos);
    if (hook_) hook_(m_, d_.get(), cmd_);
  } else {
    at_step_start_ = true;
    mj_forward(m_, d_.get());
    at_step_start_ = false;
  }
  if (!failure_.empty()) throw SimulationError(failure_);
}

void Simulation::checkHealth() {
  // Divergence first: MuJoCo resets the data when the state blows up, and a controller
  // evaluated at that reset state may then report a misleading failure of its own.
  const mjData* d = d_.get();
  bool finite = true;
  for (int i = 0; i < m_->nq; ++i) finite = finite && std::isfinite(d->qpos[i]);
  for (int i = 0; i < m_->nv; ++i) finite = finite && std::isfinite(d->qvel[i]);
  if (!finite || badStateWarnings(d) > warnings_at_start_) {
    throw SimulationError("simulation diverged in the step ending at t = " + std::to_string(steps_ * opt_.dt_s) +
                          " s (non-finite or huge accelerations; MuJoCo reset the state)");
  }
  if (!failure_.empty()) throw SimulationError(failure_);
}

}  // namespace robosim::sim
