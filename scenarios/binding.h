// Bindings of scenario parameters to model quantities: applied to the plant and to the
// controller model alike (a controller of a robot with m2 = 12 kg knows m2 = 12 kg), except for
// plant-only quantities (an unknown payload), which only the plant carries.
#pragma once

#include <string>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "scenarios/params.h"

namespace robosim::scenarios {

struct Binding {
  enum class Target { kBodyMass, kBodyCom, kBodyInertia, kTendonStiffness, kGravity, kPlanarLinkLength, kJointRange, kLinkOffset };
  std::string key;      // parameter
  Target target;
  std::string element;  // body or tendon name
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // kBodyCom: com = value * direction
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();     // kLinkOffset: pos = value * direction + offset
  bool plant_only = false;

  static Binding bodyMass(std::string key, std::string body) { return {std::move(key), Target::kBodyMass, std::move(body)}; }
  // The centre of mass at value * direction in the body frame.
  static Binding bodyCom(std::string key, std::string body, Eigen::Vector3d direction) {
    Binding b{std::move(key), Target::kBodyCom, std::move(body)};
    b.direction = direction;
    return b;
  }
  // Principal inertia about the centre of mass, body axes: a number (isotropic) or a 3-vector.
  static Binding bodyInertia(std::string key, std::string body) {
    return {std::move(key), Target::kBodyInertia, std::move(body)};
  }
  static Binding tendonStiffness(std::string key, std::string tendon) {
    return {std::move(key), Target::kTendonStiffness, std::move(tendon)};
  }
  static Binding gravity(std::string key) { return {std::move(key), Target::kGravity, ""}; }
  // The length of planar link body 'link<i>' (its rod, mass kept: sim::setPlanarLinkLength).
  static Binding planarLinkLength(std::string key, int i) {
    return {std::move(key), Target::kPlanarLinkLength, "link" + std::to_string(i)};
  }
  // A body or site at value * direction + offset in its parent's frame (a DH length), the parent's
  // link geom stretched to it (sim::setLinkOffset).
  static Binding linkOffset(std::string key, std::string element, Eigen::Vector3d direction,
                            Eigen::Vector3d offset = Eigen::Vector3d::Zero()) {
    Binding b{std::move(key), Target::kLinkOffset, std::move(element)};
    b.direction = direction;
    b.offset = offset;
    return b;
  }
  // The joint's range [-value, value] (and the joint limited).
  static Binding symmetricJointRange(std::string key, std::string joint) {
    return {std::move(key), Target::kJointRange, std::move(joint)};
  }
  Binding& plantOnly() {
    plant_only = true;
    return *this;
  }
  // "mass of body 'link2'" etc., for --list-params and summary.json.
  std::string describe() const;
};

// Writes the bound parameter values into m (then mj_setConst). Throws core::ModelError naming the
// binding when m lacks the element.
void applyBindings(mjModel* m, const std::vector<Binding>& bindings, const ParamSet& params, bool is_plant);

}  // namespace robosim::scenarios
