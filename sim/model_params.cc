#include "sim/model_params.h"

#include <cmath>

#include "sim/model_loader.h"

namespace robosim::sim {

int bodyId(const mjModel* m, const std::string& body) {
  const int id = mj_name2id(m, mjOBJ_BODY, body.c_str());
  if (id >= 0) return id;
  std::string names;
  for (int b = 1; b < m->nbody; ++b) {
    names += (names.empty() ? "" : ", ") + std::string(mj_id2name(m, mjOBJ_BODY, b));
  }
  throw ModelError("model has no body '" + body + "' (bodies: " + names + ")");
}

void setBodyMass(mjModel* m, const std::string& body, double mass_kg) {
  if (!(mass_kg > 0)) throw ModelError("mass of body '" + body + "' must be > 0, got " + std::to_string(mass_kg));
  m->body_mass[bodyId(m, body)] = mass_kg;
}

void setBodyCom(mjModel* m, const std::string& body, const Eigen::Vector3d& com_B) {
  const int id = bodyId(m, body);
  for (int i = 0; i < 3; ++i) m->body_ipos[3 * id + i] = com_B[i];
}

void setBodyInertia(mjModel* m, const std::string& body, const Eigen::Vector3d& I) {
  if (!(I.minCoeff() > 0)) throw ModelError("inertia of body '" + body + "' must be > 0");
  if (I[0] + I[1] < I[2] || I[0] + I[2] < I[1] || I[1] + I[2] < I[0]) {
    throw ModelError("inertia of body '" + body + "' violates the triangle inequality");
  }
  const int id = bodyId(m, body);
  for (int i = 0; i < 3; ++i) m->body_inertia[3 * id + i] = I[i];
  // Principal axes aligned with the body frame.
  m->body_iquat[4 * id + 0] = 1;
  m->body_iquat[4 * id + 1] = m->body_iquat[4 * id + 2] = m->body_iquat[4 * id + 3] = 0;
}

void setTendonStiffness(mjModel* m, const std::string& tendon, double stiffness) {
  const int id = mj_name2id(m, mjOBJ_TENDON, tendon.c_str());
  if (id < 0) throw ModelError("model has no tendon '" + tendon + "'");
  if (!(stiffness > 0)) throw ModelError("stiffness of tendon '" + tendon + "' must be > 0");
  m->tendon_stiffness[id] = stiffness;
}

void setGravityMagnitude(mjModel* m, double g0) {
  const double norm = mju_norm3(m->opt.gravity);
  if (!(norm > 0)) throw ModelError("model has no gravity whose magnitude could be set");
  if (!(g0 >= 0) || !std::isfinite(g0)) throw ModelError("gravity magnitude must be >= 0, got " + std::to_string(g0));
  for (int i = 0; i < 3; ++i) m->opt.gravity[i] *= g0 / norm;
}

void setPlanarLinkLength(mjModel* m, int i, double L, double mass) {
  if (!(L > 0)) throw ModelError("link length must be > 0, got " + std::to_string(L));
  const std::string name = "link" + std::to_string(i);
  const int body = bodyId(m, name);
  // The drawn rod: a capsule geom of the link's name (the MJCF); a URDF twin may have none.
  const int geom = mj_name2id(m, mjOBJ_GEOM, name.c_str());
  const bool capsule = geom >= 0 && m->geom_type[geom] == mjGEOM_CAPSULE;
  // The rod's end: the next link's joint, or the end-effector site on the last link.
  const int next = mj_name2id(m, mjOBJ_BODY, ("link" + std::to_string(i + 1)).c_str());
  if (next >= 0 && m->body_parentid[next] == body) {
    m->body_pos[3 * next] = L;
  } else {
    const int ee = mj_name2id(m, mjOBJ_SITE, "ee");
    const int ee_body = mj_name2id(m, mjOBJ_BODY, "ee");
    if (ee >= 0 && m->site_bodyid[ee] == body) m->site_pos[3 * ee] = L;
    else if (ee_body >= 0 && m->body_parentid[ee_body] == body) m->body_pos[3 * ee_body] = L;
    else throw ModelError("'" + name + "' has neither a child link nor the end effector 'ee'");
  }
  setBodyMass(m, name, mass);
  setBodyCom(m, name, Eigen::Vector3d(L / 2, 0, 0));
  // A uniform thin rod, as the exercises state: mL^2/12 about its centre, normal to it, whatever
  // radius the capsule is drawn with (so a URDF twin without geoms gets the same). Its axial
  // inertia is zero; MuJoCo needs it positive, and motion in the plane never excites it.
  const double perp = mass * L * L / 12;
  setBodyInertia(m, name, Eigen::Vector3d(1e-9 * perp, perp, perp));
  if (!capsule) return;
  m->geom_pos[3 * geom] = L / 2;
  m->geom_size[3 * geom + 1] = L / 2;
  m->geom_rbound[geom] = L / 2 + m->geom_size[3 * geom];
}

void setLinkOffset(mjModel* m, const std::string& name, const Eigen::Vector3d& dir, double value,
                   const Eigen::Vector3d& offset) {
  if (!(value > 0) || !std::isfinite(value)) throw ModelError("offset of '" + name + "' must be > 0, got " + std::to_string(value));
  // A body wins over a site of the same name: moving the body carries its sites along.
  const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
  const int site = body >= 0 ? -1 : mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (site < 0 && body < 0) throw ModelError("model has no site or body '" + name + "'");
  const Eigen::Vector3d pos = value * dir + offset;
  mjtNum* target = site >= 0 ? m->site_pos + 3 * site : m->body_pos + 3 * body;
  for (int i = 0; i < 3; ++i) target[i] = pos[i];
  if (offset.norm() > 0) return;
  const int parent = site >= 0 ? m->site_bodyid[site] : m->body_parentid[body];
  const char* parent_name = mj_id2name(m, mjOBJ_BODY, parent);
  const int geom = parent_name ? mj_name2id(m, mjOBJ_GEOM, parent_name) : -1;
  if (geom < 0 || (m->geom_type[geom] != mjGEOM_CAPSULE && m->geom_type[geom] != mjGEOM_CYLINDER)) return;
  // The geom's axis is its local z; stretch it only if it runs along dir from the origin.
  mjtNum z[3], ez[3] = {0, 0, 1};
  mju_rotVecQuat(z, ez, m->geom_quat + 4 * geom);
  const Eigen::Vector3d axis(z[0], z[1], z[2]), centre(m->geom_pos[3 * geom], m->geom_pos[3 * geom + 1], m->geom_pos[3 * geom + 2]);
  const double half = m->geom_size[3 * geom + 1];
  if (std::abs(std::abs(axis.dot(dir.normalized())) - 1) > 1e-9 || (centre - half * dir.normalized()).norm() > 1e-9) return;
  for (int i = 0; i < 3; ++i) m->geom_pos[3 * geom + i] = 0.5 * pos[i];
  m->geom_size[3 * geom + 1] = 0.5 * value * dir.norm();
  m->geom_rbound[geom] = m->geom_size[3 * geom + 1] + m->geom_size[3 * geom];
}

void setSymmetricJointRange(mjModel* m, const std::string& joint, double half) {
  const int j = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
  if (j < 0) throw ModelError("model has no joint '" + joint + "'");
  if (!(half > 0) || !std::isfinite(half)) throw ModelError("range of joint '" + joint + "' must be > 0, got " + std::to_string(half));
  m->jnt_range[2 * j] = -half;
  m->jnt_range[2 * j + 1] = half;
  m->jnt_limited[j] = 1;
}

void finalizeParams(mjModel* m) {
  DataPtr d(mj_makeData(m));
  mj_setConst(m, d.get());
}

}  // namespace robosim::sim
