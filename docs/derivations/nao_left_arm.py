#!/usr/bin/env python3
"""nao_left_arm (seed 002 ex. 1): the hand base of the NAO left arm in the torso frame, from the
technical sheet's elementary chain (offsets in mm there, m here; joint axes of the sheet, NAO's own
senses), cross-checked by the DH chain T_A_0 * 0A_1 ... 3A_4 of models/README.md.

Technical sheet (seed 002): Torso -> LShoulderPitch (0, 98, 100) mm, -> LShoulderRoll (0, 0, 0),
-> LElbowYaw (105, 15, 0), -> LElbowRoll (0, 0, 0), -> LWristYaw (55.95, 0, 0) (the hand base).
Axes (torso frame x forward, y left, z up, arm stretched forward at zero): ShoulderPitch about y,
ShoulderRoll about z, ElbowYaw about x, ElbowRoll about z. Test file:
scenarios/nao_left_arm/nao_left_arm_test.cc (joint values are NAO's angles, as --set q0 / q_target take them).
"""
import math
import sys

sys.dont_write_bytecode = True
from common import Report, matmul, homogeneous, rot_x, rot_y, rot_z, dh  # noqa: E402

SHOULDER_OFFSET_Y, SHOULDER_OFFSET_Z = 0.098, 0.100       # m
UPPER_ARM, ELBOW_OFFSET_Y, LOWER_ARM = 0.105, 0.015, 0.05595


def hand_elementary(q):
    """T(S) Ry(q1) Rz(q2) T(UpperArm, ElbowOffsetY, 0) Rx(q3) Rz(q4) T(LowerArm, 0, 0), origin."""
    I3 = rot_z(0.0)
    T = homogeneous(I3, [0.0, SHOULDER_OFFSET_Y, SHOULDER_OFFSET_Z])
    T = matmul(T, homogeneous(rot_y(q[0]), [0, 0, 0]))            # LShoulderPitch
    T = matmul(T, homogeneous(rot_z(q[1]), [0, 0, 0]))            # LShoulderRoll
    T = matmul(T, homogeneous(I3, [UPPER_ARM, ELBOW_OFFSET_Y, 0.0]))
    T = matmul(T, homogeneous(rot_x(q[2]), [0, 0, 0]))            # LElbowYaw
    T = matmul(T, homogeneous(rot_z(q[3]), [0, 0, 0]))            # LElbowRoll
    T = matmul(T, homogeneous(I3, [LOWER_ARM, 0.0, 0.0]))         # hand base (LWristYaw)
    return [T[r][3] for r in range(3)], T


def T_torso_0():
    """T_A_0 = [x_T, -z_T, y_T | S]: z0 = ShoulderPitch axis = y_T, x0 = x_T (seed's matrix, 0.098 m)."""
    return [[1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, SHOULDER_OFFSET_Y],
            [0.0, -1.0, 0.0, SHOULDER_OFFSET_Z],
            [0.0, 0.0, 0.0, 1.0]]


DH_TABLE = [  # alpha, a, d, theta offset (models/README.md)
    (math.pi / 2, 0.0, 0.0, 0.0),
    (math.pi / 2, ELBOW_OFFSET_Y, 0.0, math.pi / 2),
    (-math.pi / 2, 0.0, UPPER_ARM, 0.0),
    (0.0, LOWER_ARM, 0.0, -math.pi / 2),
]


def hand_dh(q):
    T = T_torso_0()
    for (al, a, d, off), qi in zip(DH_TABLE, q):
        T = matmul(T, dh(al, a, d, qi + off))
    return [T[r][3] for r in range(3)]


def main():
    rep = Report("nao_left_arm: derived vs scenarios/nao_left_arm/nao_left_arm_test.cc")
    stretch, _ = hand_elementary([0.0, 0.0, 0.0, 0.0])            # all NAO angles zero: stretched forward
    rep.near("hand_stretch[0]", stretch[0], 0.16095, 1e-12)
    rep.near("hand_stretch[1]", stretch[1], 0.113, 1e-12)
    T0 = T_torso_0()
    rep.near("T_torso_0[7] (row-major, ShoulderOffsetY)", T0[1][3], 0.098, 1e-15)
    rep.same("dh_table rows", len(DH_TABLE), 4)
    poses = [([0.5, 0.3, -1.0, -0.8], (0.1386372014, 0.1341622082, 0.06274666880)),
             ([-1.0, 1.0, 0.5, -0.2], (0.04875955154, 0.2353302706, 0.1660753607)),
             ([1.2, -0.2, 0.0, -1.5], (0.03575680415, 0.03635707279, 0.008028078209))]
    worst_dh = 0.0
    for q, expect in poses:
        h, _ = hand_elementary(q)
        for i, axis in enumerate("xyz"):
            rep.near("hand_final %s at q=%s" % (axis, ",".join("%g" % x for x in q)), h[i], expect[i], 1e-9)
        worst_dh = max(worst_dh, max(abs(a - b) for a, b in zip(h, hand_dh(q))))
    worst_dh = max(worst_dh, max(abs(a - b) for a, b in zip(stretch, hand_dh([0.0] * 4))))
    rep.below("DH chain vs elementary chain, max |diff| [m]", worst_dh, 1e-12)
    rep.info("hand_stretch [m]", stretch)
    rep.info("DH angles of the stretched pose", [0.0 + o for (_, _, _, o) in DH_TABLE])
    rep.finish()


if __name__ == "__main__":
    main()
