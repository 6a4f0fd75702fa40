// DH model of the NAO left arm (seed 002 ex. 1), derived from the technical sheet's joint
// axes and offsets (derivation in models/README.md), independent of the MJCF:
//   T_torso_0 = [x_T, -z_T, y_T | (0, ShoulderOffsetY, ShoulderOffsetZ)]   (z0 = pitch axis)
//   i  alpha    a              d               theta
//   1  +pi/2    0              0               q1
//   2  +pi/2    ElbowOffsetY   0               q2 + pi/2
//   3  -pi/2    0              UpperArmLength  q3
//   4   0       LowerArmLength 0               q4 - pi/2
// with q = (LShoulderPitch, LShoulderRoll, LElbowYaw, LElbowRoll) in NAO's own senses;
// the arm stretched forward is q = 0, i.e. DH angles (0, pi/2, 0, -pi/2).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "scenarios/reference/dh_lagrangian.h"

namespace robosim::reference::nao_left_arm {

struct Lengths {
  double shoulder_offset_y = 0.098, shoulder_offset_z = 0.100, upper_arm = 0.105, elbow_offset_y = 0.015,
         lower_arm = 0.05595;  // [m]
};

Eigen::Matrix4d torsoToFrame0(const Lengths& l = {});
// Rows with theta = the constant offsets (add q_NAO); inertial data left empty.
std::vector<DhLink> dhTable(const Lengths& l = {});
// Hand base (DH frame 4) in the torso frame.
Eigen::Matrix4d handBase(const Eigen::Vector4d& q, const Lengths& l = {});

}  // namespace robosim::reference::nao_left_arm
