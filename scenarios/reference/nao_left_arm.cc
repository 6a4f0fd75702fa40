#include "scenarios/reference/nao_left_arm.h"

#include <cmath>

namespace robosim::reference::nao_left_arm {

Eigen::Matrix4d torsoToFrame0(const Lengths& l) {
  Eigen::Matrix4d T;
  T << 1, 0, 0, 0,
       0, 0, 1, l.shoulder_offset_y,
       0, -1, 0, l.shoulder_offset_z,
       0, 0, 0, 1;
  return T;
}

std::vector<DhLink> dhTable(const Lengths& l) {
  std::vector<DhLink> rows(4);
  rows[0].row = {M_PI / 2, 0, 0, 0};
  rows[1].row = {M_PI / 2, l.elbow_offset_y, 0, M_PI / 2};
  rows[2].row = {-M_PI / 2, 0, l.upper_arm, 0};
  rows[3].row = {0, l.lower_arm, 0, -M_PI / 2};
  return rows;
}

Eigen::Matrix4d handBase(const Eigen::Vector4d& q, const Lengths& l) {
  return torsoToFrame0(l) * dhFrames(dhTable(l), q).back();
}

}  // namespace robosim::reference::nao_left_arm
