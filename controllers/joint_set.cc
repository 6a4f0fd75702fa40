#include "controllers/joint_set.h"

#include <mujoco/mujoco.h>

#include "core/errors.h"

namespace robosim::controllers {

JointSet JointSet::resolve(const core::ModelTerms& model, const std::vector<std::string>& joints, const std::string& who) {
  JointSet s;
  const mjModel* m = model.model();
  for (const std::string& name : joints) {
    const int dof = model.dofOfJoint(name);
    const int j = m->dof_jntid[dof];
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      throw core::ConfigError(who + ": joint '" + name + "' is not a hinge or slide joint");
    }
    if (!model.actuated()[dof]) throw core::ConfigError(who + ": joint '" + name + "' is passive: the plant cannot actuate it");
    for (int other : s.dofs) {
      if (other == dof) throw core::ConfigError(who + ": joint '" + name + "' listed twice");
    }
    s.names.push_back(name);
    s.dofs.push_back(dof);
    s.qpos.push_back(m->jnt_qposadr[j]);
    s.units.push_back(model.dofUnit(dof));
  }
  return s;
}

}  // namespace robosim::controllers
