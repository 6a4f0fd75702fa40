#include "core/model_terms.h"

#include <algorithm>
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
      minus_(Eigen::VectorXd::Zero(m->nv)),
      vel_v_(6 * m->nbody, 0.0),
      acc_(6 * m->nbody, 0.0),
      frc_(6 * m->nbody, 0.0) {
  for (int j = 0; j < m->njnt; ++j) {
    hinges_and_slides_ = hinges_and_slides_ && (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE);
  }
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
  if (m_->ntendon > 0) {
    // Tendon lengths and velocities feed the passive forces: MuJoCo's full stages.
    mj_fwdPosition(m_, d);
    mj_fwdVelocity(m_, d);
  } else {
    // The smooth-dynamics part of the position and velocity stages: no collision, constraints
    // or factorization, which the terms do not use (half the cost of the full stages).
    mj_kinematics(m_, d);
    mj_comPos(m_, d);
    mj_crb(m_, d);
    mj_comVel(m_, d);
    mj_passive(m_, d);
    mj_rne(m_, d, 0, d->qfrc_bias);
  }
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

// Spatial algebra in MuJoCo's convention (6-vectors rotation first, com-based frame; cinert as
// (Ixx, Iyy, Izz, Ixy, Ixz, Iyz, m c, m)), for the one-pass Coriolis product.
namespace {
void crossMotion(double res[6], const double* a, const double* b) {  // motion a x motion b
  res[0] = a[1] * b[2] - a[2] * b[1];
  res[1] = a[2] * b[0] - a[0] * b[2];
  res[2] = a[0] * b[1] - a[1] * b[0];
  res[3] = a[1] * b[5] - a[2] * b[4] + a[4] * b[2] - a[5] * b[1];
  res[4] = a[2] * b[3] - a[0] * b[5] + a[5] * b[0] - a[3] * b[2];
  res[5] = a[0] * b[4] - a[1] * b[3] + a[3] * b[1] - a[4] * b[0];
}
void addCrossForce(double res[6], const double* a, const double* f, double scale) {  // += scale (a x* f)
  res[0] += scale * (a[1] * f[2] - a[2] * f[1] + a[4] * f[5] - a[5] * f[4]);
  res[1] += scale * (a[2] * f[0] - a[0] * f[2] + a[5] * f[3] - a[3] * f[5]);
  res[2] += scale * (a[0] * f[1] - a[1] * f[0] + a[3] * f[4] - a[4] * f[3]);
  res[3] += scale * (a[1] * f[5] - a[2] * f[4]);
  res[4] += scale * (a[2] * f[3] - a[0] * f[5]);
  res[5] += scale * (a[0] * f[4] - a[1] * f[3]);
}
void mulInert(double res[6], const double* i, const double* v) {
  res[0] = i[0] * v[0] + i[3] * v[1] + i[4] * v[2] - i[8] * v[4] + i[7] * v[5];
  res[1] = i[3] * v[0] + i[1] * v[1] + i[5] * v[2] + i[8] * v[3] - i[6] * v[5];
  res[2] = i[4] * v[0] + i[5] * v[1] + i[2] * v[2] - i[7] * v[3] + i[6] * v[4];
  res[3] = i[8] * v[1] - i[7] * v[2] + i[9] * v[3];
  res[4] = i[6] * v[2] - i[8] * v[0] + i[9] * v[4];
  res[5] = i[7] * v[0] - i[6] * v[1] + i[9] * v[5];
}
}  // namespace

void ModelTerms::coriolisTimes(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  if (!own_valid_) throw std::logic_error("ModelTerms::coriolisTimes needs evaluate() (own data), not extract()");
  mjData* d = own_.get();
  if (hinges_and_slides_) {
    // RNE without gravity or acceleration, every quadratic velocity product replaced by its
    // symmetric bilinear form in (q̇, v): body velocities u (of v) beside d->cvel (of q̇), bias
    // accelerations 1/2 (cdof_dot(q̇) v + cdof_dot(v) q̇), forces I a + 1/2 (w x* I u + u x* I w).
    const int nb = m_->nbody;
    std::fill(vel_v_.begin(), vel_v_.begin() + 6, 0.0);
    std::fill(acc_.begin(), acc_.begin() + 6, 0.0);
    double u[6], dot_v[6], Iu[6], Iw[6];
    for (int b = 1; b < nb; ++b) {
      const int parent = m_->body_parentid[b], adr = m_->body_dofadr[b];
      for (int k = 0; k < 6; ++k) {
        u[k] = vel_v_[6 * parent + k];
        acc_[6 * b + k] = acc_[6 * parent + k];
      }
      for (int j = adr; j < adr + m_->body_dofnum[b]; ++j) {
        const double* s = d->cdof + 6 * j;
        crossMotion(dot_v, u, s);  // cdof_dot of v: the velocity before this dof, as mj_comVel does
        for (int k = 0; k < 6; ++k) {
          acc_[6 * b + k] += 0.5 * (d->cdof_dot[6 * j + k] * v[j] + dot_v[k] * qd_[j]);
          u[k] += s[k] * v[j];
        }
      }
      for (int k = 0; k < 6; ++k) vel_v_[6 * b + k] = u[k];
      const double* I = d->cinert + 10 * b;
      const double* w = d->cvel + 6 * b;
      mulInert(frc_.data() + 6 * b, I, acc_.data() + 6 * b);
      mulInert(Iu, I, u);
      mulInert(Iw, I, w);
      addCrossForce(frc_.data() + 6 * b, w, Iu, 0.5);
      addCrossForce(frc_.data() + 6 * b, u, Iw, 0.5);
    }
    for (int b = nb - 1; b > 0; --b) {
      const int parent = m_->body_parentid[b];
      if (parent > 0) {
        for (int k = 0; k < 6; ++k) frc_[6 * parent + k] += frc_[6 * b + k];
      }
    }
    for (int j = 0; j < m_->nv; ++j) {
      const double* s = d->cdof + 6 * j;
      const double* f = frc_.data() + 6 * m_->dof_bodyid[j];
      out[j] = s[0] * f[0] + s[1] * f[1] + s[2] * f[2] + s[3] * f[3] + s[4] * f[4] + s[5] * f[5];
    }
    return;
  }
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
