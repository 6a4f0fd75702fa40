// Every scenario, by name: the one list the binaries, the run command and the tests use.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/scenario.h"

namespace robosim::scenarios {

struct ScenarioEntry {
  std::string name;
  std::unique_ptr<Scenario> (*make)();
};

const std::vector<ScenarioEntry>& scenarioCatalog();
// Throws std::invalid_argument listing the catalog if the name is unknown.
const ScenarioEntry& findScenario(const std::string& name);

// One factory per scenario file.
std::unique_ptr<Scenario> makeRpTaskFrameFL();
std::unique_ptr<Scenario> makeMassPulleyPid();
std::unique_ptr<Scenario> makeMassPulleyIlc();
std::unique_ptr<Scenario> makePolar2rAdaptive();
std::unique_ptr<Scenario> makePlanar3rJointRange();
std::unique_ptr<Scenario> makePlanar3rTaskFrame();
std::unique_ptr<Scenario> makePlanar2rCircle();
std::unique_ptr<Scenario> makeRpMinTime();
std::unique_ptr<Scenario> makeSpatial4rKinematics();
std::unique_ptr<Scenario> makeNaoLeftArm();
std::unique_ptr<Scenario> makeEnergyDecay();
std::unique_ptr<Scenario> makeTaskPriorityEnergy();
std::unique_ptr<Scenario> makeElasticJointEnergy();
std::unique_ptr<Scenario> makeFtContact();

}  // namespace robosim::scenarios
