#include "scenarios/binding.h"

#include "core/errors.h"
#include "sim/model_params.h"

namespace robosim::scenarios {

std::string Binding::describe() const {
  std::string what;
  switch (target) {
    case Target::kBodyMass: what = "mass of body '" + element + "'"; break;
    case Target::kBodyCom: what = "centre of mass of body '" + element + "'"; break;
    case Target::kBodyInertia: what = "inertia of body '" + element + "'"; break;
    case Target::kTendonStiffness: what = "stiffness of tendon '" + element + "'"; break;
    case Target::kGravity: what = "gravity magnitude"; break;
    case Target::kPlanarLinkLength: what = "length of planar link '" + element + "'"; break;
    case Target::kLinkOffset: what = "position of '" + element + "' in its parent link"; break;
    case Target::kJointRange: what = "range [-value, value] of joint '" + element + "'"; break;
  }
  return what + (plant_only ? " (plant only)" : "");
}

void applyBindings(mjModel* m, const std::vector<Binding>& bindings, const ParamSet& params, bool is_plant) {
  for (const Binding& b : bindings) {
    if (b.plant_only && !is_plant) continue;
    const Eigen::VectorXd v = params.vector(b.key);
    try {
      switch (b.target) {
        case Binding::Target::kBodyMass: sim::setBodyMass(m, b.element, v[0]); break;
        case Binding::Target::kBodyCom: sim::setBodyCom(m, b.element, v[0] * b.direction); break;
        case Binding::Target::kBodyInertia:
          sim::setBodyInertia(m, b.element, v.size() == 3 ? Eigen::Vector3d(v) : Eigen::Vector3d::Constant(v[0]));
          break;
        case Binding::Target::kTendonStiffness: sim::setTendonStiffness(m, b.element, v[0]); break;
        case Binding::Target::kGravity: sim::setGravityMagnitude(m, v[0]); break;
        case Binding::Target::kPlanarLinkLength: {
          const int body = mj_name2id(m, mjOBJ_BODY, b.element.c_str());
          if (body < 0) throw core::ModelError("model has no body '" + b.element + "'");
          sim::setPlanarLinkLength(m, std::stoi(b.element.substr(4)), v[0], m->body_mass[body]);
          break;
        }
        case Binding::Target::kJointRange: sim::setSymmetricJointRange(m, b.element, v[0]); break;
        case Binding::Target::kLinkOffset: sim::setLinkOffset(m, b.element, b.direction, v[0], b.offset); break;
      }
    } catch (const core::ModelError& e) {
      throw core::ModelError("parameter '" + b.key + "' (" + b.describe() + ") on the " +
                             (is_plant ? "plant" : "controller model") + ": " + e.what());
    }
  }
  sim::finalizeParams(m);
}

}  // namespace robosim::scenarios
