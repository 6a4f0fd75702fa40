#include "sim/model_params.h"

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

void finalizeParams(mjModel* m) {
  DataPtr d(mj_makeData(m));
  mj_setConst(m, d.get());
}

}  // namespace robosim::sim
