#include "scenarios/reference/dh.h"

#include <cmath>

namespace robosim::reference {

Eigen::Matrix4d dhTransform(const DhRow& r) {
  const double ct = std::cos(r.theta), st = std::sin(r.theta), ca = std::cos(r.alpha), sa = std::sin(r.alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca,  st * sa, r.a * ct,
       st,  ct * ca, -ct * sa, r.a * st,
        0,       sa,       ca,      r.d,
        0,        0,        0,        1;
  return A;
}

Eigen::Matrix4d dhChain(const std::vector<DhRow>& rows) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (const auto& r : rows) T = T * dhTransform(r);
  return T;
}

}  // namespace robosim::reference
