#include "core/model_terms.h"

#include <stdexcept>

#include "core/errors.h"

namespace robosim::core {

namespace {
std::string namesOf(const mjModel* m, mjtObj type, int count, int first) {
  std::string names;
  for (int i = first; i < count; ++i) {
    const char* n = mj_id2name(m, type, i);
    if (n && *n) names += (names.empty() ? "" : ", ") + std::string(n);
  }
  return names.empty() ? "none" : names;
}
}  // namespace

ModelTerms::ModelTerms(const mjModel* m, const std::vector<std::string>& frames)
    : m_(m),
      own_(mj_makeData(m)),
      actuated_(m->nv, true),
      M_(Eigen::MatrixXd::Zero(m->nv, m->nv)),
      g_(Eigen::VectorXd::Zero(m->nv)),
      c_(Eigen::VectorXd::Zero(m->nv)),
      bias_(Eigen::VectorXd::Zero(m->nv)),
      passive_(Eigen::VectorXd::Zero(m->nv)),
      qd_(Eigen::VectorXd::Zero(m->nv)),
      plus_(Eigen::VectorXd::Zero(m->nv)),
      minus_(Eigen::VectorXd::Zero(m->nv)) {
  for (const std::string& name : frames) {
    FrameSlot f;
    f.frame.name = name;
    f.site = mj_name2id(m, mjOBJ_SITE, name.c_str());
    f.body = f.site >= 0 ? m->site_bodyid[f.site] : mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (f.body < 0) {
      throw ConfigError("model has no site or body named '" + name + "' (sites: " + namesOf(m, mjOBJ_SITE, m->nsite, 0) +
                        "; bodies: " + namesOf(m, mjOBJ_BODY, m->nbody, 1) + ")");
    }
    for (int b = f.body; b > 0; b = m->body_parentid[b]) {
      for (int k = 0; k < m->body_dofnum[b]; ++k) f.chain_dofs.push_back(m->body_dofadr[b] + k);
    }
    f.frame.p.setZero();
    f.frame.R.setIdentity();
    f.frame.J.setZero(6, m->nv);
    f.frame.Jdot_qd.setZero();
    frames_.push_back(std::move(f));
  }
}

void ModelTerms::evaluate(const double* q, const double* qd) {
  mjData* d = own_.get();
  for (int i = 0; i < m_->nq; ++i) d->qpos[i] = q[i];
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = qd[i];
  mj_fwdPosition(m_, d);
  mj_fwdVelocity(m_, d);
  readFrom(d);
  own_valid_ = true;
}

void ModelTerms::extract(const mjData* d) {
  readFrom(d);
  own_valid_ = false;
}

void ModelTerms::readFrom(const mjData* d) {
  mj_fullM(m_, M_.data(), d->qM);  // symmetric, so row/column major agree
  for (int i = 0; i < m_->nv; ++i) {
    bias_[i] = d->qfrc_bias[i];
    passive_[i] = d->qfrc_passive[i];
    qd_[i] = d->qvel[i];
  }
  computeGravity(d);
  c_ = bias_ - g_;
  for (FrameSlot& f : frames_) computeFrame(d, f);
}

// g(q) = -sum_b J_com,b^T m_b g_W: for each dof j, minus the power of the gravity wrench on the
// subtree it moves, expressed at the com-frame origin O of the tree (MuJoCo's cdof convention,
// rotation first): g_j = -(w_j . ((c_sub - O) x F) + v_j . F), F = m_sub g_W. Position stage only.
void ModelTerms::computeGravity(const mjData* d) {
  g_.setZero();
  if (m_->opt.disableflags & mjDSBL_GRAVITY) return;
  const mjtNum* gw = m_->opt.gravity;
  for (int j = 0; j < m_->nv; ++j) {
    const int b = m_->dof_bodyid[j];
    const double ms = m_->body_subtreemass[b];
    const mjtNum* c = d->subtree_com + 3 * b;
    const mjtNum* o = d->subtree_com + 3 * m_->body_rootid[b];
    const mjtNum* cd = d->cdof + 6 * j;
    const double F[3] = {ms * gw[0], ms * gw[1], ms * gw[2]};
    const double r[3] = {c[0] - o[0], c[1] - o[1], c[2] - o[2]};
    double tau[3];
    mju_cross(tau, r, F);
    g_[j] = -(cd[0] * tau[0] + cd[1] * tau[1] + cd[2] * tau[2] + cd[3] * F[0] + cd[4] * F[1] + cd[5] * F[2]);
  }
}

void ModelTerms::computeFrame(const mjData* d, FrameSlot& f) {
  Frame& F = f.frame;
  const mjtNum* pos = f.site >= 0 ? d->site_xpos + 3 * f.site : d->xpos + 3 * f.body;
  const mjtNum* mat = f.site >= 0 ? d->site_xmat + 9 * f.site : d->xmat + 9 * f.body;
  for (int i = 0; i < 3; ++i) {
    F.p[i] = pos[i];
    for (int k = 0; k < 3; ++k) F.R(i, k) = mat[3 * i + k];  // xmat is row-major
  }
  double* jacp = F.J.data();            // rows 0-2 (row-major 3 x nv)
  double* jacr = F.J.data() + 3 * m_->nv;  // rows 3-5
  if (f.site >= 0) {
    mj_jacSite(m_, d, jacp, jacr, f.site);
  } else {
    mj_jacBody(m_, d, jacp, jacr, f.body);
  }

  // J̇q̇ is the frame's acceleration at q̈ = 0 (MuJoCo 2.2 has no mj_jacDot): the body's
  // spatial acceleration a = sum over its chain of cdof_dot q̇ (rotation:translation, at the
  // com-frame origin), moved to the point, plus the classical term w x v_p.
  double acc[6] = {0, 0, 0, 0, 0, 0};
  for (int j : f.chain_dofs) {
    for (int k = 0; k < 6; ++k) acc[k] += d->cdof_dot[6 * j + k] * d->qvel[j];
  }
  const mjtNum* vel = d->cvel + 6 * f.body;  // (rot:lin) at the com-frame origin
  const mjtNum* com = d->subtree_com + 3 * m_->body_rootid[f.body];
  double r[3], v_p[3], tmp[3], a_p[3];
  for (int i = 0; i < 3; ++i) r[i] = F.p[i] - com[i];
  mju_cross(tmp, vel, r);
  for (int i = 0; i < 3; ++i) v_p[i] = vel[3 + i] + tmp[i];
  mju_cross(tmp, acc, r);
  for (int i = 0; i < 3; ++i) a_p[i] = acc[3 + i] + tmp[i];
  mju_cross(tmp, vel, v_p);
  for (int i = 0; i < 3; ++i) {
    F.Jdot_qd[i] = a_p[i] + tmp[i];
    F.Jdot_qd[3 + i] = acc[i];
  }
}

void ModelTerms::coriolisTimes(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  if (!own_valid_) throw std::logic_error("ModelTerms::coriolisTimes needs evaluate() (own data), not extract()");
  mjData* d = own_.get();
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = qd_[i] + v[i];
  mj_comVel(m_, d);
  mj_rne(m_, d, 0, plus_.data());
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = qd_[i] - v[i];
  mj_comVel(m_, d);
  mj_rne(m_, d, 0, minus_.data());
  out = 0.25 * (plus_ - minus_);
  // Back to (q, q̇), so that the data stays that of the evaluated state.
  for (int i = 0; i < m_->nv; ++i) d->qvel[i] = qd_[i];
  mj_comVel(m_, d);
}

void ModelTerms::setActuated(std::vector<bool> actuated) {
  if (static_cast<int>(actuated.size()) != m_->nv) {
    throw ConfigError("actuated-dof mask has " + std::to_string(actuated.size()) + " entries, the model has nv = " +
                      std::to_string(m_->nv));
  }
  actuated_ = std::move(actuated);
}

int ModelTerms::dofOfJoint(const std::string& joint) const {
  const int j = mj_name2id(m_, mjOBJ_JOINT, joint.c_str());
  if (j < 0) throw ConfigError("model has no joint '" + joint + "' (joints: " + namesOf(m_, mjOBJ_JOINT, m_->njnt, 0) + ")");
  return m_->jnt_dofadr[j];
}

std::string ModelTerms::dofName(int dof) const {
  const int j = m_->dof_jntid[dof];
  const char* n = mj_id2name(m_, mjOBJ_JOINT, j);
  std::string name = n && *n ? n : "dof" + std::to_string(dof);
  int ndof = 0;
  for (int k = 0; k < m_->nv; ++k) ndof += m_->dof_jntid[k] == j;
  if (ndof > 1) name += "_" + std::to_string(dof - m_->jnt_dofadr[j]);
  return name;
}

const char* ModelTerms::dofUnit(int dof) const {
  const int j = m_->dof_jntid[dof];
  const int type = m_->jnt_type[j];
  if (type == mjJNT_SLIDE) return "m";
  if (type == mjJNT_HINGE || type == mjJNT_BALL) return "rad";
  return dof - m_->jnt_dofadr[j] < 3 ? "m" : "rad";  // free joint: translation first
}

}  // namespace robosim::core
