#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.h"

namespace robosim::sim {

using core::CommandKind;

namespace {
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}
// NaN, infinite or beyond MuJoCo's own sanity bound.
bool bad(double x) { return !(std::abs(x) <= mjMAXVAL); }
}  // namespace

Simulation::Simulation(const mjModel* plant, const mjModel* controller_model, core::Controller& controller,
                       SimulationOptions options)
    : bound_(plant),
      stepped_(mj_copyModel(nullptr, plant)),
      m_(stepped_.get()),
      d_(mj_makeData(m_)),
      cm_(controller_model ? controller_model : plant),
      controller_(controller),
      opt_(std::move(options)),
      request_(controller.request()),
      shared_terms_(cm_ == plant && !request_.coriolis_products),
      actuation_(plant, opt_.actuated_joints) {
  if (!(opt_.dt_s > 0) || !std::isfinite(opt_.dt_s)) throw std::invalid_argument("dt must be a finite number > 0");
  if (cm_->nq != m_->nq || cm_->nv != m_->nv) {
    throw core::ModelError("controller model has nq=" + std::to_string(cm_->nq) + ", nv=" + std::to_string(cm_->nv) +
                           " but the plant has nq=" + std::to_string(m_->nq) + ", nv=" + std::to_string(m_->nv));
  }
  const double period = opt_.control_period_s > 0 ? opt_.control_period_s : opt_.dt_s;
  steps_per_sample_ = std::max(1L, std::lround(period / opt_.dt_s));
  if (opt_.timing == ControlTiming::kSampled &&
      std::abs(steps_per_sample_ * opt_.dt_s - period) > 1e-9 * std::max(period, opt_.dt_s)) {
    throw std::invalid_argument("control_period (" + num(period) + " s) must be a whole multiple of dt (" +
                                num(opt_.dt_s) + " s)");
  }
  setStepSize(opt_.dt_s);
  terms_ = std::make_unique<core::ModelTerms>(cm_, request_.frames);
  terms_->setActuated(actuation_.actuated());
  for (const std::string& name : request_.sensors) {
    const int id = mj_name2id(m_, mjOBJ_SENSOR, name.c_str());
    if (id < 0) throw core::ConfigError("controller '" + controller.name() + "' reads sensor '" + name + "', which the plant lacks");
    sensor_ids_.push_back(id);
    obs_.sensors.push_back(Eigen::VectorXd::Zero(m_->sensor_dim[id]));
  }
  if (controller.commandKind() == CommandKind::kJointVelocity && opt_.velocity == VelocityRealization::kServo &&
      !actuation_.allActuated()) {
    throw core::ConfigError("the velocity servo needs every dof actuated");
  }
  controller_.configure(*terms_);

  const int nv = m_->nv, na = m_->na, nx = static_cast<int>(controller_.state().size());
  out_.command.kind = controller_.commandKind();
  out_.command.value.setZero(nv);
  out_.state_dot.setZero(nx);
  out_.signals.setZero(static_cast<Eigen::Index>(controller_.signals().size()));
  x_.setZero(nx);
  x_stage_.setZero(nx);
  x0_.setZero(nx);
  obs_.q.setZero(m_->nq);
  obs_.qd.setZero(nv);
  obs_.model = terms_.get();
  memory_.setZero(static_cast<Eigen::Index>(controller_.memory().size()));
  controller_.initialMemory(memory_);
  obs_.memory = &memory_;
  tau_.setZero(nv);
  acc_.setZero(nv);
  qpos0_.setZero(m_->nq);
  qvel0_.setZero(nv);
  act0_.setZero(na);
  vbar_.setZero(nv);
  for (Derivative& k : k_) {
    k.qvel.setZero(nv);
    k.qacc.setZero(nv);
    k.act_dot.setZero(na);
    k.x_dot.setZero(nx);
  }
  breakpoints_ = opt_.breakpoints_s;
  for (double b : controller_.breakpoints()) breakpoints_.push_back(b);
  std::sort(breakpoints_.begin(), breakpoints_.end());
  breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
}

Simulation::~Simulation() = default;

bool Simulation::dynamicsMode() const {
  return controller_.commandKind() == CommandKind::kTorque || opt_.velocity == VelocityRealization::kServo;
}

bool Simulation::controllerDue(bool first_stage) const {
  return opt_.timing == ControlTiming::kContinuous || (first_stage && sample_due_);
}

void Simulation::startTrial(const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0) {
  if (trial_open_) throw std::logic_error("startTrial() while trial " + std::to_string(trial_) + " is open");
  if (q0.size() != m_->nq || qd0.size() != m_->nv) {
    throw std::invalid_argument("initial state has |q0| = " + std::to_string(q0.size()) + ", |qd0| = " +
                                std::to_string(qd0.size()) + "; the model needs " + std::to_string(m_->nq) +
                                " and " + std::to_string(m_->nv));
  }
  ++trial_;
  trial_open_ = true;
  steps_ = 0;
  failure_ = nullptr;
  mjData* d = d_.get();
  mj_resetData(m_, d);
  for (int i = 0; i < m_->nq; ++i) d->qpos[i] = q0[i];
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = qd0[i];
  d->time = 0;
  mj_fwdPosition(m_, d);
  mj_sensorPos(m_, d);
  mj_fwdVelocity(m_, d);
  mj_sensorVel(m_, d);
  fillObservation(0);
  controller_.reset(obs_, x_);
  out_.command.value.setZero();
  out_.state_dot.setZero();
  out_.signals.setZero();
}

void Simulation::fillObservation(double t) {
  const mjData* d = d_.get();
  obs_.t = t;
  obs_.trial = trial_;
  for (int i = 0; i < m_->nq; ++i) obs_.q[i] = d->qpos[i];
  for (int i = 0; i < m_->nv; ++i) obs_.qd[i] = d->qvel[i];
  for (size_t s = 0; s < sensor_ids_.size(); ++s) {
    const int id = sensor_ids_[s];
    for (int k = 0; k < m_->sensor_dim[id]; ++k) obs_.sensors[s][k] = d->sensordata[m_->sensor_adr[id] + k];
  }
  if (shared_terms_) {
    terms_->extract(d);
  } else {
    terms_->evaluate(d->qpos, d->qvel);
  }
}

void Simulation::runController(double t) {
  fillObservation(t);
  out_.failure = nullptr;
  controller_.compute(obs_, x_stage_, out_);
  if (out_.failure && !failure_) {
    failure_ = out_.failure;
    failure_detail_ = "controller '" + controller_.name() + "' failed at t = " + num(t) + " s: " + out_.failure;
  }
  for (int i = 0; i < m_->nv; ++i) {
    const double u = out_.command.value[i];
    if (!std::isfinite(u) && !failure_) {
      failure_ = "non-finite command";
      failure_detail_ = "controller '" + controller_.name() + "' produced a non-finite command at t = " + num(t) + " s";
    }
    if (u != 0 && !actuation_.actuated()[i] && std::isfinite(u)) {
      throw core::ConfigError("controller '" + controller_.name() + "' commands the passive dof '" +
                              terms_->dofName(i) + "', which the plant cannot actuate");
    }
  }
  if (!out_.state_dot.allFinite() && !failure_) {
    failure_ = "non-finite state derivative";
    failure_detail_ = "controller '" + controller_.name() + "' produced a non-finite state derivative at t = " + num(t) + " s";
  }
}

void Simulation::actuate() {
  mjData* d = d_.get();
  if (out_.command.kind == CommandKind::kTorque) {
    actuation_.applyTorque(d, out_.command.value);
    return;
  }
  // Velocity servo: computed torque on the plant's own model, tau = M Kv (qd_cmd - qd) + c + g - passive.
  for (int i = 0; i < m_->nv; ++i) acc_[i] = opt_.servo_gain_per_s * (out_.command.value[i] - d->qvel[i]);
  mj_mulM(m_, d, tau_.data(), acc_.data());
  for (int i = 0; i < m_->nv; ++i) tau_[i] += d->qfrc_bias[i] - d->qfrc_passive[i];
  actuation_.applyGeneralizedForce(d, tau_);
}

void Simulation::evaluateStage(double t, bool controller_due, bool dynamics) {
  mjData* d = d_.get();
  const bool energy = m_->opt.enableflags & mjENBL_ENERGY, sensors = m_->nsensor > 0;
  d->time = t;
  mj_fwdPosition(m_, d);
  if (sensors) mj_sensorPos(m_, d);
  if (energy) mj_energyPos(m_, d);
  mj_fwdVelocity(m_, d);
  if (sensors) mj_sensorVel(m_, d);
  if (energy) mj_energyVel(m_, d);
  if (controller_due) runController(t);
  if (!dynamics) return;
  actuate();
  mj_fwdActuation(m_, d);
  mj_fwdAcceleration(m_, d);
  mj_fwdConstraint(m_, d);
  if (sensors) mj_sensorAcc(m_, d);
}

void Simulation::record() {
  if (hook_) hook_(Sample{trial_, d_->time, m_, d_.get(), out_.command, out_.signals, x_stage_, memory_});
}

void Simulation::throwIfFailed() const {
  if (failure_) throw SimulationError(failure_detail_);
}

void Simulation::eulerStep(double t0, double h, bool first, bool dynamics) {
  mjData* d = d_.get();
  x_stage_ = x_;
  evaluateStage(t0, controllerDue(first), dynamics);
  if (!dynamics) {
    for (int i = 0; i < m_->nv; ++i) d->qvel[i] = out_.command.value[i];
  }
  if (first) record();
  throwIfFailed();
  x_ += h * out_.state_dot;
  if (dynamics) {
    mj_Euler(m_, d);  // semi-implicit, with MuJoCo's implicit joint damping; time += h
  } else {
    mj_integratePos(m_, d->qpos, out_.command.value.data(), h);
    d->time = t0 + h;
  }
}

void Simulation::rk4Step(double t0, double h, bool stage4_left_limit, bool first, bool dynamics) {
  static const double c[3] = {0.5, 0.5, 1.0};
  static const double b[4] = {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6};
  mjData* d = d_.get();
  const int nq = m_->nq, nv = m_->nv, na = m_->na;
  for (int i = 0; i < nq; ++i) qpos0_[i] = d->qpos[i];
  for (int i = 0; i < nv; ++i) qvel0_[i] = d->qvel[i];
  for (int i = 0; i < na; ++i) act0_[i] = d->act[i];
  x0_ = x_;

  auto store = [&](Derivative& k) {
    for (int i = 0; i < nv; ++i) {
      k.qvel[i] = dynamics ? d->qvel[i] : out_.command.value[i];
      k.qacc[i] = dynamics ? d->qacc[i] : 0;
    }
    for (int i = 0; i < na; ++i) k.act_dot[i] = d->act_dot[i];
    k.x_dot = out_.state_dot;
  };

  x_stage_ = x0_;
  evaluateStage(t0, controllerDue(first), dynamics);
  if (!dynamics) {
    for (int i = 0; i < nv; ++i) d->qvel[i] = out_.command.value[i];
  }
  if (first) record();
  throwIfFailed();
  store(k_[0]);
  for (int s = 1; s < 4; ++s) {
    const double a = c[s - 1] * h;
    const Derivative& prev = k_[s - 1];
    for (int i = 0; i < nq; ++i) d->qpos[i] = qpos0_[i];
    mj_integratePos(m_, d->qpos, prev.qvel.data(), a);
    for (int i = 0; i < nv; ++i) d->qvel[i] = dynamics ? qvel0_[i] + a * prev.qacc[i] : prev.qvel[i];
    for (int i = 0; i < na; ++i) d->act[i] = act0_[i] + a * prev.act_dot[i];
    x_stage_ = x0_ + a * prev.x_dot;
    // A stage on a breakpoint that ends the interval sees the reference's left limit.
    const double ts = (s == 3 && stage4_left_limit) ? std::nextafter(t0 + h, -INFINITY) : t0 + a;
    evaluateStage(ts, controllerDue(false), dynamics);
    throwIfFailed();
    store(k_[s]);
  }

  vbar_.setZero();
  for (int s = 0; s < 4; ++s) vbar_ += b[s] * k_[s].qvel;
  for (int i = 0; i < nq; ++i) d->qpos[i] = qpos0_[i];
  mj_integratePos(m_, d->qpos, vbar_.data(), h);
  for (int i = 0; i < nv; ++i) {
    double acc = 0;
    for (int s = 0; s < 4; ++s) acc += b[s] * k_[s].qacc[i];
    d->qvel[i] = dynamics ? qvel0_[i] + h * acc : k_[3].qvel[i];
  }
  for (int i = 0; i < na; ++i) {
    double ad = 0;
    for (int s = 0; s < 4; ++s) ad += b[s] * k_[s].act_dot[i];
    d->act[i] = act0_[i] + h * ad;
    const int u = i + m_->nu - na;  // as mj_advance: activations are clamped to actrange
    if (m_->actuator_actlimited[u]) {
      d->act[i] = std::clamp(d->act[i], m_->actuator_actrange[2 * u], m_->actuator_actrange[2 * u + 1]);
    }
  }
  x_ = x0_;
  for (int s = 0; s < 4; ++s) x_ += (h * b[s]) * k_[s].x_dot;
  d->time = t0 + h;
}

double Simulation::breakpointNear(double t) const {
  for (double b : breakpoints_) {
    if (std::abs(b - t) <= 1e-9 * opt_.dt_s) return b;
  }
  return NAN;
}

void Simulation::step() {
  if (!trial_open_) throw std::logic_error("Simulation::step() outside a trial: call startTrial() first");
  throwIfFailed();
  const bool continuous = opt_.timing == ControlTiming::kContinuous;
  sample_due_ = continuous || steps_ % steps_per_sample_ == 0;
  const double h = opt_.dt_s, t0 = d_->time, t1 = t0 + h;
  // Sub-interval ends strictly inside (t0, t1); sampled control holds, so it is not split.
  double ends[9];
  int nends = 0;
  if (continuous) {
    for (double b : breakpoints_) {
      if (b > t0 + 1e-9 * h && b < t1 - 1e-9 * h && nends < 8) ends[nends++] = b;
    }
  }
  ends[nends++] = t1;
  const bool dynamics = dynamicsMode();
  double start = t0;
  for (int i = 0; i < nends; ++i) {
    const double end = ends[i];
    const bool left = continuous && !std::isnan(breakpointNear(end));
    setStepSize(end - start);
    if (opt_.integrator == Integrator::kEuler) {
      eulerStep(start, end - start, i == 0, dynamics);
    } else {
      rk4Step(start, end - start, left, i == 0, dynamics);
    }
    start = end;
  }
  setStepSize(h);
  ++steps_;
  // Time on the exact grid (no drift over long runs), snapped onto a breakpoint it meets.
  d_->time = steps_ * h;
  const double b = breakpointNear(d_->time);
  if (!std::isnan(b)) d_->time = b;
  checkHealth();
}

void Simulation::endTrial() {
  if (!trial_open_) throw std::logic_error("Simulation::endTrial() without an open trial");
  trial_open_ = false;
  throwIfFailed();
  const bool dynamics = dynamicsMode();
  sample_due_ = opt_.timing == ControlTiming::kContinuous || steps_ % steps_per_sample_ == 0;
  x_stage_ = x_;
  evaluateStage(d_->time, controllerDue(true), dynamics);
  if (!dynamics) {
    for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = out_.command.value[i];
  }
  record();
  throwIfFailed();
  fillObservation(d_->time);
  controller_.endTrial(obs_, x_);
  controller_.updateMemory(obs_, x_, memory_);
  for (Eigen::Index i = 0; i < memory_.size(); ++i) {
    if (bad(memory_[i])) {
      throw SimulationError("controller '" + controller_.name() + "': its memory '" + controller_.memory()[i].name +
                            "' is not finite after trial " + std::to_string(trial_ + 1));
    }
  }
}

void Simulation::setMemory(const Eigen::VectorXd& memory) {
  if (trial_open_) throw std::logic_error("Simulation::setMemory() while a trial is open");
  if (memory.size() != memory_.size()) {
    throw std::invalid_argument("memory has " + std::to_string(memory.size()) + " entries; controller '" +
                                controller_.name() + "' declares " + std::to_string(memory_.size()));
  }
  memory_ = memory;
}

void Simulation::checkHealth() {
  const mjData* d = d_.get();
  bool ok = true;
  for (int i = 0; i < m_->nq; ++i) ok = ok && !bad(d->qpos[i]);
  for (int i = 0; i < m_->nv; ++i) ok = ok && !bad(d->qvel[i]);
  for (int i = 0; i < m_->na; ++i) ok = ok && !bad(d->act[i]);
  for (int i = 0; i < x_.size(); ++i) ok = ok && !bad(x_[i]);
  if (!ok) {
    throw SimulationError("simulation diverged in the step ending at t = " + num(d->time) + " s of trial " +
                          std::to_string(trial_ + 1) + " (non-finite state, or beyond |1e10|)");
  }
}

}  // namespace robosim::sim
