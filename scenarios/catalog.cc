#include "scenarios/catalog.h"

#include <stdexcept>

namespace robosim::scenarios {

const std::vector<ScenarioEntry>& scenarioCatalog() {
  static const std::vector<ScenarioEntry> entries = {
      {"rp_task_frame_fl", makeRpTaskFrameFL},
      {"mass_pulley_pid", makeMassPulleyPid},
      {"mass_pulley_ilc", makeMassPulleyIlc},
      {"polar2r_adaptive", makePolar2rAdaptive},
      {"planar3r_joint_range", makePlanar3rJointRange},
      {"planar3r_task_frame", makePlanar3rTaskFrame},
      {"planar2r_circle", makePlanar2rCircle},
      {"rp_min_time", makeRpMinTime},
      {"spatial4r_kinematics", makeSpatial4rKinematics},
      {"nao_left_arm", makeNaoLeftArm},
      {"energy_decay", makeEnergyDecay},
      {"task_priority_energy", makeTaskPriorityEnergy},
      {"elastic_joint_energy", makeElasticJointEnergy},
      {"ft_contact", makeFtContact},
  };
  return entries;
}

const ScenarioEntry& findScenario(const std::string& name) {
  std::string names;
  for (const auto& e : scenarioCatalog()) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown scenario '" + name + "' (scenarios: " + names + ")");
}

}  // namespace robosim::scenarios
