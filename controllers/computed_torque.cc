#include "controllers/computed_torque.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "controllers/gains.h"
#include "core/errors.h"

namespace robosim::controllers {

namespace {
const char* kWorldAxis[3] = {"x", "y", "z"};
}  // namespace

ComputedTorque::ComputedTorque(ComputedTorqueParams params) : p_(std::move(params)) {
  const bool joint = p_.joint_reference != nullptr, point = p_.point.has_value();
  if (joint == point) {
    throw core::ConfigError(std::string("computed_torque: needs a joint reference or a point reference, ") +
                            (joint ? "got both" : "got neither"));
  }
  if (point) {
    const core::PointTask& t = *p_.point;
    m_ = static_cast<int>(t.axes.size());
    if (m_ < 1 || m_ > 3) throw core::ConfigError("computed_torque: a point task has 1 to 3 axes, got " + std::to_string(m_));
    for (int i = 0; i < m_; ++i) {
      if (t.axes[i] < 0 || t.axes[i] > 2) {
        throw core::ConfigError("computed_torque: task axis " + std::to_string(t.axes[i]) + " is not 0 (x), 1 (y) or 2 (z)");
      }
      for (int j = 0; j < i; ++j) {
        if (t.axes[j] == t.axes[i]) throw core::ConfigError("computed_torque: task axis " + std::to_string(t.axes[i]) + " repeated");
      }
    }
    if (!t.reference) throw core::ConfigError("computed_torque: the point task has no reference");
  } else {
    m_ = static_cast<int>(p_.joints.size());
    if (m_ < 1) throw core::ConfigError("computed_torque: a joint reference over no joints");
  }
  if (reference().dim() != m_) {
    throw core::ConfigError("computed_torque: the reference has dimension " + std::to_string(reference().dim()) + ", the task " + std::to_string(m_));
  }
  requireGain("computed_torque", "kp", p_.kp, m_);
  requireGain("computed_torque", "kd", p_.kd, m_);
  if (!(p_.min_pivot_ratio > 0)) throw core::ConfigError("computed_torque: min_pivot_ratio must be > 0");
  for (auto* v : {&yd_, &vd_, &ad_, &r_}) v->setZero(m_);
}

core::ObservationRequest ComputedTorque::request() const {
  if (p_.point) return {{p_.point->frame}, {}, false};
  return {};
}

std::vector<double> ComputedTorque::breakpoints() const { return reference().breakpoints(); }

void ComputedTorque::configure(const core::ModelTerms& model) {
  const mjModel* m = model.model();
  nv_ = model.nv();
  signal_names_.clear();
  signal_units_.clear();
  if (p_.point) {
    for (int a : p_.point->axes) {
      signal_names_.push_back(std::string("e_") + kWorldAxis[a]);
      signal_units_.push_back("m");
    }
  } else {
    joints_ = JointSet::resolve(model, p_.joints, "computed_torque");
    for (size_t j = 0; j < joints_.names.size(); ++j) {
      signal_names_.push_back("e_" + joints_.names[j]);
      signal_units_.push_back(joints_.units[j]);
    }
  }
  actuated_dofs_.clear();
  for (int i = 0; i < nv_; ++i) {
    if (model.actuated()[i]) actuated_dofs_.push_back(i);
  }
  na_ = static_cast<int>(actuated_dofs_.size());
  equalities_.clear();
  for (int e = 0; e < m->neq; ++e) {
    if (!m->eq_active[e]) continue;
    const char* name = mj_id2name(m, mjOBJ_EQUALITY, e);
    const std::string label = name ? std::string("'") + name + "'" : "#" + std::to_string(e);
    if (m->eq_type[e] != mjEQ_JOINT) {
      throw core::ConfigError("computed_torque handles joint equality constraints only; the controller model's equality " +
                              label + " is of another type");
    }
    JointEquality q{};
    const int j1 = m->eq_obj1id[e], j2 = m->eq_obj2id[e];
    q.dof1 = m->jnt_dofadr[j1];
    q.qpos1 = m->jnt_qposadr[j1];
    q.dof2 = j2 >= 0 ? m->jnt_dofadr[j2] : -1;
    q.qpos2 = j2 >= 0 ? m->jnt_qposadr[j2] : -1;
    for (int k = 0; k < 5; ++k) q.coef[k] = m->eq_data[mjNEQDATA * e + k];
    equalities_.push_back(q);
  }
  ne_ = static_cast<int>(equalities_.size());
  // Unknowns q̈ (nv), u (na), λ (ne); equations: dynamics (nv), reference (m), constraints (ne).
  if (m_ != na_) {
    throw core::ConfigError("computed_torque: the reference has " + std::to_string(m_) + " coordinate(s) and the plant actuates " +
                            std::to_string(na_) + " dof(s): the torques are determined only when the two are equal");
  }
  const int n = nv_ + na_ + ne_;
  K_.setZero(n, n);
  rhs_.setZero(n);
  sol_.setZero(n);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(n);
}

std::vector<core::SignalSpec> ComputedTorque::signals() const {
  std::vector<core::SignalSpec> s;
  for (size_t i = 0; i < signal_names_.size(); ++i) {
    s.push_back({signal_names_[i], signal_units_[i], p_.point ? "error p_d - p, world" : "error q_d - q"});
  }
  return s;
}

void ComputedTorque::compute(const core::Observation& obs, const Eigen::VectorXd&, core::ControllerOutput& out) {
  const core::ModelTerms& T = *obs.model;
  reference().evaluate(obs.t, yd_, vd_, ad_);
  K_.setZero();
  // Dynamics rows: M q̈ - S_a^T u - E^T λ = passive - (c + g).
  K_.topLeftCorner(nv_, nv_) = T.M();
  for (int k = 0; k < na_; ++k) K_(actuated_dofs_[k], nv_ + k) = -1;
  rhs_.head(nv_) = T.passive() - T.bias();
  // Reference rows: D q̈ = r.
  const int r0 = nv_;
  if (p_.point) {
    const core::Frame& F = T.frame(0);
    for (int i = 0; i < m_; ++i) {
      const int a = p_.point->axes[i];
      const double e = yd_[i] - F.p[a], ed = vd_[i] - F.J.row(a).dot(obs.qd);
      r_[i] = ad_[i] + p_.kd[i] * ed + p_.kp[i] * e - F.Jdot_qd[a];
      K_.row(r0 + i).head(nv_) = F.J.row(a);
      out.signals[i] = e;
    }
  } else {
    for (int i = 0; i < m_; ++i) {
      const double e = yd_[i] - obs.q[joints_.qpos[i]], ed = vd_[i] - obs.qd[joints_.dofs[i]];
      r_[i] = ad_[i] + p_.kd[i] * ed + p_.kp[i] * e;
      K_(r0 + i, joints_.dofs[i]) = 1;
      out.signals[i] = e;
    }
  }
  rhs_.segment(r0, m_) = r_;
  // Constraint rows, q1 = poly(q2 - q2_0) + q1_0: q̈1 - f'(q2) q̈2 = f''(q2) q̇2^2; the multiplier λ
  // enters the dynamics along the same row (E^T λ).
  const int c0 = nv_ + m_;
  const double* qpos0 = T.model()->qpos0;
  for (int k = 0; k < ne_; ++k) {
    const JointEquality& q = equalities_[k];
    K_(c0 + k, q.dof1) = 1;
    K_(q.dof1, nv_ + na_ + k) -= 1;
    double rhs = 0;
    if (q.dof2 >= 0) {
      const double x = obs.q[q.qpos2] - qpos0[q.qpos2], xd = obs.qd[q.dof2];
      const double* a = q.coef;
      const double f1 = a[1] + x * (2 * a[2] + x * (3 * a[3] + x * 4 * a[4]));
      const double f2 = 2 * a[2] + x * (6 * a[3] + x * 12 * a[4]);
      K_(c0 + k, q.dof2) = -f1;
      K_(q.dof2, nv_ + na_ + k) += f1;
      rhs = f2 * xd * xd;
    }
    rhs_[c0 + k] = rhs;
  }
  lu_.compute(K_);
  const auto pivots = lu_.matrixLU().diagonal().cwiseAbs();
  out.command.value.setZero();
  if (!(pivots.minCoeff() > p_.min_pivot_ratio * pivots.maxCoeff())) {
    out.failure = p_.point ? "computed torque: the task Jacobian (or the constrained system) is singular"
                           : "computed torque: the constrained joint system is singular";
    return;
  }
  sol_.noalias() = lu_.solve(rhs_);
  for (int k = 0; k < na_; ++k) out.command.value[actuated_dofs_[k]] = sol_[nv_ + k];
}

}  // namespace robosim::controllers
