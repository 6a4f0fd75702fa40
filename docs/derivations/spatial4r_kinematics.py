#!/usr/bin/env python3
"""spatial4r_kinematics (seed 004 ex. 1-2): the DH chain of Tab. 1, its geometric linear Jacobian
J_L (z_{i-1} x (p - o_{i-1}), numerical), the minimum-norm q'_b = J_L# v_b at q = 0, the q3 values
where J_L loses rank for every q1, q2, the stretched-upward tip, and how long q' = J_L# v_b can hold
v_b from q = 0 before the arm meets a singularity (RK4 with step halving, and the reach closed form).

Exercise data: DH Tab. 1 alpha = (-pi/2, 0, -pi/2, 0), a = (0, a2, a3, 0), d = (d1, 0, 0, d4),
theta = q; SCENARIOS.md: d1 = 0.333, a2 = 0.45, a3 = 0.1, d4 = 0.5 m; v_b = (1, 0, 1) m/s at q = 0.
The test's second set: d1 = 0.4, a2 = 0.5, a3 = 0.2, d4 = 0.3 m.
Test file: scenarios/spatial4r_kinematics/spatial4r_kinematics_test.cc.
"""
import math
import sys

sys.dont_write_bytecode = True
from common import (Report, dh, matmul, matvec, cross, vsub, vadd, vscale, norm, det, transpose,
                    pinv_full_row_rank, rk4_step, bisect)  # noqa: E402


class Robot:
    def __init__(self, d1, a2, a3, d4):
        self.d1, self.a2, self.a3, self.d4 = d1, a2, a3, d4
        self.alpha = [-math.pi / 2, 0.0, -math.pi / 2, 0.0]
        self.a = [0.0, a2, a3, 0.0]
        self.d = [d1, 0.0, 0.0, d4]

    def frames(self, q):
        """0A_i for i = 0..4 (products of the DH matrices of Tab. 1)."""
        A = [[[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]]
        for i in range(4):
            A.append(matmul(A[-1], dh(self.alpha[i], self.a[i], self.d[i], q[i])))
        return A

    def p4(self, q, tool=(0.0, 0.0, 0.0)):
        A4 = self.frames(q)[4]
        return [A4[r][3] + sum(A4[r][c] * tool[c] for c in range(3)) for r in range(3)]

    def JL(self, q):
        """Linear part of the geometric Jacobian: column i = z_{i-1} x (p4 - o_{i-1})."""
        A = self.frames(q)
        p = [A[4][r][3] for r in range(3)]
        cols = []
        for i in range(4):
            z = [A[i][r][2] for r in range(3)]
            o = [A[i][r][3] for r in range(3)]
            cols.append(cross(z, vsub(p, o)))
        return transpose(cols)


def singular_q3(rob):
    """q3 in (-pi, pi] where det of J_L's first three columns vanishes whatever q1, q2 are: roots at
    one (q1, q2) that are roots at a second (q1, q2) too."""
    def f(q3, q1, q2):
        return det([row[:3] for row in rob.JL([q1, q2, q3, 0.0])])
    roots = []
    n = 720
    grid = [-math.pi + 2 * math.pi * i / n for i in range(n + 1)]
    for a, b in zip(grid, grid[1:]):
        if f(a, 0.3, 0.2) * f(b, 0.3, 0.2) < 0:
            r = bisect(lambda x: f(x, 0.3, 0.2), a, b)
            if abs(f(r, -0.7, 1.1)) < 1e-12:
                roots.append(r)
    return sorted(roots, reverse=True)


def regular_until(rob, vb, h0=1e-4, t_max=5.0):
    """Integrates q' = J_L#(q) v_b from q = 0 with RK4; a step is refused (and h halved) when the
    3 x 3 block of J_L changes sign of determinant or stops realizing v_b; stops when h < 1e-12."""
    def f(t, q):
        return matvec(pinv_full_row_rank(rob.JL(q)), vb)

    def sdet(q):
        return det([row[:3] for row in rob.JL(q)])
    q, t, h = [0.0] * 4, 0.0, h0
    s0 = math.copysign(1.0, sdet(q))
    p0 = rob.p4(q)
    while h > 1e-12 and t < t_max:
        try:
            qn = rk4_step(f, t, q, h)
            ok = (sdet(qn) * s0 > 0 and
                  norm(vsub(rob.p4(qn), vadd(p0, vscale(t + h, vb)))) < 1e-7)
        except (ZeroDivisionError, ValueError, OverflowError):
            ok = False
        if ok:
            q, t = qn, t + h
        else:
            h /= 2
    return t


def reach_closed_form(rob, vb):
    """The line p(t) = p4(0) + v_b t leaves the reachable shell |p - o1| <= a2 + sqrt(a3^2 + d4^2)
    (o1 = (0, 0, d1), the shoulder) where the forearm is fully stretched: a3 s3 + d4 c3 = 0."""
    o1 = [0.0, 0.0, rob.d1]
    r = vsub(rob.p4([0.0] * 4), o1)
    rmax = rob.a2 + math.hypot(rob.a3, rob.d4)
    A, B, C = sum(x * x for x in vb), 2 * sum(x * y for x, y in zip(r, vb)), sum(x * x for x in r) - rmax ** 2
    return (-B + math.sqrt(B * B - 4 * A * C)) / (2 * A)


def main():
    rep = Report("spatial4r_kinematics: derived vs scenarios/spatial4r_kinematics/spatial4r_kinematics_test.cc")
    vb = [1.0, 0.0, 1.0]
    rob = Robot(0.333, 0.45, 0.1, 0.5)
    qdb = matvec(pinv_full_row_rank(rob.JL([0.0] * 4)), vb)       # minimum-norm solution of J_L q' = v_b
    rep.near("qd_b[1]", qdb[1], -1.777777777778, 1e-11)
    rep.near("qd_b[2]", qdb[2], -0.2222222222222, 1e-11)
    q3s = singular_q3(rob)
    rep.same("number of q3 roots", len(q3s), 2)
    rep.near("q3_singular[0]", q3s[0], 1.768191886645, 1e-11)
    rep.near("q3_singular[1]", q3s[1], -1.373400766945, 1e-11)
    qs = [0.0, -math.pi / 2, -math.pi / 2, 0.0]                    # stretched upward (seed 004, Fig. 4)
    rep.near("p_stretch[2]", rob.p4(qs)[2], 0.333 + 0.45 + 0.5, 1e-12)
    rep.info("qd_b (defaults) [rad/s]", qdb)
    rep.info("p_stretch", rob.p4(qs))
    rep.info("tcp at q = 0 (TCP (0, 0.1, 0.2) in frame 4)", rob.p4([0.0] * 4, (0.0, 0.1, 0.2)))
    rep.info("J_L(0)", rob.JL([0.0] * 4))

    # --set d1=0.4 --set a2=0.5 --set a3=0.2 --set d4=0.3
    rob2 = Robot(0.4, 0.5, 0.2, 0.3)
    qdb2 = matvec(pinv_full_row_rank(rob2.JL([0.0] * 4)), vb)
    rep.near("set 2: qd_b[1]", qdb2[1], -0.6666666666667, 1e-11)
    rep.near("set 2: qd_b[2]", qdb2[2], -2.666666666667, 1e-11)
    rep.near("set 2: vb_regular_until (RK4, step halving)", regular_until(rob2, vb), 0.1468105589, 2e-5)
    rep.near("set 2: vb_regular_until (reach closed form)", reach_closed_form(rob2, vb), 0.1468105589, 2e-5)
    rep.finish()


if __name__ == "__main__":
    main()
