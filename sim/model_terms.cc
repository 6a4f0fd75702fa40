#include "sim/model_terms.h"

namespace robosim::sim {

ModelTerms::ModelTerms(const mjModel* m, const std::string& point)
    : m_(m), own_(mj_makeData(m)), M_(m->nv, m->nv), bias_(m->nv), J_W_(3, m->nv) {
  site_ = mj_name2id(m, mjOBJ_SITE, point.c_str());
  if (site_ >= 0) {
    body_ = m->site_bodyid[site_];
  } else {
    body_ = mj_name2id(m, mjOBJ_BODY, point.c_str());
    if (body_ < 0) throw ModelError("model has no site or body named '" + point + "'");
  }
  for (int b = body_; b > 0; b = m->body_parentid[b]) {
    for (int k = 0; k < m->body_dofnum[b]; ++k) chain_dofs_.push_back(m->body_dofadr[b] + k);
  }
  M_.setZero();
  bias_.setZero();
  p_W_.setZero();
  Jdqd_W_.setZero();
  J_W_.setZero();
}

void ModelTerms::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  mjData* d = own_.get();
  for (int i = 0; i < m_->nq; ++i) d->qpos[i] = q[i];
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = qd[i];
  // The smooth-dynamics part of the position and velocity stages; no collision or solver.
  mj_kinematics(m_, d);
  mj_comPos(m_, d);
  mj_crb(m_, d);
  mj_comVel(m_, d);
  mj_rne(m_, d, 0, d->qfrc_bias);
  extract(d);
}

void ModelTerms::extract(const mjData* d) {
  mj_fullM(m_, M_.data(), d->qM);  // symmetric, so row/column major agree
  for (int i = 0; i < m_->nv; ++i) bias_[i] = d->qfrc_bias[i];

  if (site_ >= 0) {
    for (int i = 0; i < 3; ++i) p_W_[i] = d->site_xpos[3 * site_ + i];
    mj_jacSite(m_, d, J_W_.data(), nullptr, site_);
  } else {
    for (int i = 0; i < 3; ++i) p_W_[i] = d->xpos[3 * body_ + i];
    mj_jac(m_, d, J_W_.data(), nullptr, d->xpos + 3 * body_, body_);
  }

  // J̇q̇ is the point's acceleration at qacc = 0 (MuJoCo 2.2 has no mj_jacDot):
  // spatial acceleration of the body a = sum over its chain of cdof_dot * qd (rot:lin,
  // com-based frame), moved to the point, plus the classical term w x v_p.
  double acc[6] = {0, 0, 0, 0, 0, 0};
  for (int j : chain_dofs_) {
    for (int k = 0; k < 6; ++k) acc[k] += d->cdof_dot[6 * j + k] * d->qvel[j];
  }
  const mjtNum* vel = d->cvel + 6 * body_;  // (rot:lin) at the subtree com
  const mjtNum* com = d->subtree_com + 3 * m_->body_rootid[body_];
  double r[3], v_p[3], tmp[3];
  for (int i = 0; i < 3; ++i) r[i] = p_W_[i] - com[i];
  mju_cross(tmp, vel, r);
  for (int i = 0; i < 3; ++i) v_p[i] = vel[3 + i] + tmp[i];
  double a_p[3];
  mju_cross(tmp, acc, r);
  for (int i = 0; i < 3; ++i) a_p[i] = acc[3 + i] + tmp[i];
  mju_cross(tmp, vel, v_p);
  for (int i = 0; i < 3; ++i) Jdqd_W_[i] = a_p[i] + tmp[i];
}

}  // namespace robosim::sim
