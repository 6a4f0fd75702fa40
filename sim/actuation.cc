#include "sim/actuation.h"

#include "core/errors.h"

namespace robosim::sim {

namespace {
bool plainMotor(const mjModel* m, int a) {
  const int joint = m->actuator_trnid[2 * a];
  return m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_dyntype[a] == mjDYN_NONE &&
         m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_biastype[a] == mjBIAS_NONE && joint >= 0 &&
         (m->jnt_type[joint] == mjJNT_HINGE || m->jnt_type[joint] == mjJNT_SLIDE) &&
         m->actuator_gainprm[mjNGAIN * a] * m->actuator_gear[6 * a] != 0;
}
}  // namespace

Actuation::Actuation(const mjModel* m, const std::vector<std::string>& actuated_joints)
    : m_(m), actuated_(m->nv, false), dof_actuator_(m->nv, -1), torque_per_ctrl_(m->nv, 0) {
  for (int a = 0; a < m->nu; ++a) {
    if (!plainMotor(m, a)) continue;
    const int dof = m->jnt_dofadr[m->actuator_trnid[2 * a]];
    if (dof_actuator_[dof] >= 0) {  // two motors on one dof: ambiguous, use qfrc_applied
      dof_actuator_[dof] = -2;
      continue;
    }
    dof_actuator_[dof] = a;
    torque_per_ctrl_[dof] = m->actuator_gainprm[mjNGAIN * a] * m->actuator_gear[6 * a];
  }
  for (int& a : dof_actuator_) a = a < 0 ? -1 : a;

  if (!actuated_joints.empty()) {
    for (const std::string& name : actuated_joints) {
      const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      if (j < 0) throw core::ModelError("model has no joint '" + name + "' to actuate");
      int ndof = 0;
      for (int k = 0; k < m->nv; ++k) ndof += m->dof_jntid[k] == j;
      for (int k = 0; k < ndof; ++k) actuated_[m->jnt_dofadr[j] + k] = true;
    }
    return;
  }
  bool any_motor = false;
  for (int a : dof_actuator_) any_motor = any_motor || a >= 0;
  for (int i = 0; i < m->nv; ++i) actuated_[i] = !any_motor || dof_actuator_[i] >= 0;
}

bool Actuation::allActuated() const {
  for (bool a : actuated_) {
    if (!a) return false;
  }
  return true;
}

void Actuation::applyTorque(mjData* d, const Eigen::VectorXd& tau) const {
  for (int i = 0; i < m_->nv; ++i) {
    const int a = dof_actuator_[i];
    if (a >= 0) {
      d->ctrl[a] = tau[i] / torque_per_ctrl_[i];
      d->qfrc_applied[i] = 0;
    } else {
      d->qfrc_applied[i] = tau[i];
    }
  }
}

void Actuation::applyGeneralizedForce(mjData* d, const Eigen::VectorXd& tau) const {
  for (int a = 0; a < m_->nu; ++a) d->ctrl[a] = 0;
  for (int i = 0; i < m_->nv; ++i) d->qfrc_applied[i] = tau[i];
}

}  // namespace robosim::sim
