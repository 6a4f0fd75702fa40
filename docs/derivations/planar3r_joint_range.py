#!/usr/bin/env python3
"""planar3r_joint_range (seed 000 ex. 1): the null-space gradient flow q' = -alpha (I - J# J) grad H
that keeps p = f(q) = 0, integrated by RK4 with J# computed numerically at every stage, against the
closed form q1(t) = q1(0) exp(-alpha t / (12 Delta^2)) and the limit q_bar = (0, q2(0), q3(0)).

Exercise data / SCENARIOS.md defaults: L = 1 m, joint ranges [-Delta, Delta] with Delta = 3 pi / 4,
q0 = (1.0, 2 pi/3, 2 pi/3), alpha = 100, 10 s. Test file: scenarios/planar3r_joint_range/planar3r_joint_range_test.cc.
"""
import math
import sys

sys.dont_write_bytecode = True
from common import Report, eye, matmul, matvec, msub, pinv_full_row_rank, norm, rk4  # noqa: E402


def fk(q, L):
    a = [q[0], q[0] + q[1], q[0] + q[1] + q[2]]
    return [L * sum(math.cos(x) for x in a), L * sum(math.sin(x) for x in a)]


def jac(q, L):
    a = [q[0], q[0] + q[1], q[0] + q[1] + q[2]]
    return [[-L * sum(math.sin(a[k]) for k in range(j, 3)) for j in range(3)],
            [L * sum(math.cos(a[k]) for k in range(j, 3)) for j in range(3)]]


def H(q, Delta):
    """Joint range function H = 1/(2N) sum ((q_i - qbar_i) / (q_max - q_min))^2, qbar_i = 0."""
    return sum((qi / (2 * Delta)) ** 2 for qi in q) / (2 * len(q))


def gradH(q, Delta):
    """dH/dq_i = (q_i - qbar_i) / (N (q_max - q_min)^2) = q_i / (12 Delta^2) for N = 3."""
    return [qi / (len(q) * (2 * Delta) ** 2) for qi in q]


def run(q0, L, Delta, alpha, t_end, h=1e-2):
    """RK4 of q' = -alpha P(q) grad H(q), P = I - J# J from the numerical pseudoinverse.
    h = 10 ms: the rate alpha / (12 Delta^2) = 1.5 1/s makes RK4's relative error ~1e-9 of q1,
    i.e. ~1e-15 rad at the end (halving h changes nothing the tolerances see)."""
    def f(t, q):
        J = jac(q, L)
        P = msub(eye(3), matmul(pinv_full_row_rank(J), J))
        return [-alpha * x for x in matvec(P, gradH(q, Delta))]

    stats = {"drift": 0.0, "margin": float("inf")}

    def obs(t, q):
        stats["drift"] = max(stats["drift"], norm(fk(q, L)))
        stats["margin"] = min(stats["margin"], min(Delta - abs(x) for x in q))
    qf = rk4(f, q0, t_end, h, obs)
    return qf, stats


def main():
    rep = Report("planar3r_joint_range: derived vs scenarios/planar3r_joint_range/planar3r_joint_range_test.cc")
    L, Delta, alpha, t_end = 1.0, 3 * math.pi / 4, 100.0, 10.0
    rate = alpha / (12 * Delta ** 2)      # closed form: q1' = -alpha q1 / (12 Delta^2) on either class

    # Left-arm class: --set q0=-2,-2pi/3,-2pi/3
    q0 = [-2.0, -2 * math.pi / 3, -2 * math.pi / 3]
    qf, st = run(q0, L, Delta, alpha, t_end)
    # p = 0 makes the links an equilateral triangle: q2 = q3 = +2pi/3 (right arm) or -2pi/3 (left arm)
    rep.same("left: arm_class", "left" if q0[1] < 0 else "right", "left")
    rep.near("left: q_final[0] (RK4)", qf[0], -2 * math.exp(-10 * 400 / (27 * math.pi ** 2)), 1e-12)
    rep.near("left: q_final[0] (closed form)", q0[0] * math.exp(-rate * t_end),
             -2 * math.exp(-10 * 400 / (27 * math.pi ** 2)), 1e-12)
    rep.near("left: q_final[1]", qf[1], -2 * math.pi / 3, 1e-12)
    rep.near("left: H_final", H(qf, Delta), 16.0 / 243, 1e-12)
    rep.near("left: gradH_final[1]", gradH(qf, Delta)[1], -8 / (81 * math.pi), 1e-12)

    # Defaults
    q0 = [1.0, 2 * math.pi / 3, 2 * math.pi / 3]
    qf, st = run(q0, L, Delta, alpha, t_end)
    q_bar = [0.0, q0[1], q0[2]]           # limit of the flow: q1 -> 0, q2 = q3 never move (P = diag(1, 0, 0))
    rep.near("H_bar = H(q_bar)", H(q_bar, Delta), 16.0 / 243, 1e-15)
    rep.near("gradH_final[2]", gradH(qf, Delta)[2], 8 / (81 * math.pi), 1e-12)
    rep.near("min_limit_margin", st["margin"], math.pi / 12, 1e-12)
    rep.below("max_ee_drift", st["drift"], 1e-12)
    rep.info("q_final (defaults, RK4)", qf)
    rep.info("grad H(q_bar)", gradH(q_bar, Delta))

    # --set Delta=2.5 --set alpha=20 (q0 default): q1(10 s) = exp(-8/3)
    qf, st = run(q0, L, 2.5, 20.0, t_end)
    rep.near("Delta=2.5, alpha=20: q_final[0]", qf[0], math.exp(-20 * 10 / (12 * 2.5 * 2.5)), 1e-9)
    rep.finish()


if __name__ == "__main__":
    main()
