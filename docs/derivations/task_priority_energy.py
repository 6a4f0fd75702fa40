#!/usr/bin/env python3
"""task_priority_energy (seed 003 ex. 2b): a primary task acceleration realized exactly by the
torque closest to the energy-decay torque tau_N = g - (alpha/2) M q' (17)/(19), in three norms.

Derivation, independent of the seed's boxed formulas: every torque that realizes the task
acceleration satisfies the linear constraint (25)
    A tau = b,   A = J M^-1,   b = y''_cmd - J' q' + J M^-1 n,   n = c(q, q') + g(q),
so the torque closest to tau_N in the norm 1/2 ||tau - tau_N||_W^2 is the KKT solution
    tau = tau_N + W^-1 A^T (A W^-1 A^T)^-1 (b - A tau_N),
with W = M^-2 (H2), I (H1), M^-1 (H3). The seed's (23), (26), (28) are evaluated too and must
coincide with these. The closed loop M q'' + n = tau is then integrated by RK4 for the kinetic
energy at t = 3 s of each variant.

Data (SCENARIOS.md, models/planar3r_vertical.xml): 3R in a vertical plane, links 1 m, 1 kg uniform
thin rods (I = m L^2/12), gravity 9.81 m/s^2 along -y of the robot plane; alpha = 2 1/s,
q0 = (0.3, -0.5, 0.8) rad, q'0 = (1, -1, 0.5) rad/s; the task y = tip position on a circle of
R = 0.25 m traced at v = 0.5 m/s from the start point (summary params: R, v; KP = 100, KD = 20):
    y''_cmd = p_d'' + KD (p_d' - J q') + KP (p_d - f(q)).
The circle's centre and sense are not stated in SCENARIOS.md: taken here as counter-clockwise,
p_d(t) = C + R (cos(v t / R), sin(v t / R)) with C = f(q0) - (R, 0) (see README.md).
Test file: scenarios/task_priority_energy/task_priority_energy_test.cc.
"""
import math
import sys

sys.dont_write_bytecode = True
from common import (Report, uniform_rods, inv, matmul, matvec, transpose, eye, vadd, vsub, vscale,
                    dot, norm, weighted_min_norm, pinv_full_row_rank, rk4)  # noqa: E402

ROBOT = uniform_rods(3)
ALPHA, KP, KD, RADIUS, SPEED = 2.0, 100.0, 20.0, 0.25, 0.5
Q0, QD0 = [0.3, -0.5, 0.8], [1.0, -1.0, 0.5]
CENTRE = vsub(ROBOT.fk(Q0), [RADIUS, 0.0])
VARIANTS = ("23", "26", "28")


def circle(t):
    """p_d, p_d', p_d'' of the counter-clockwise circle through f(q0) (its point C + (R, 0))."""
    w = SPEED / RADIUS
    c, s = math.cos(w * t), math.sin(w * t)
    return ([CENTRE[0] + RADIUS * c, CENTRE[1] + RADIUS * s], [-SPEED * s, SPEED * c],
            [-SPEED * w * c, -SPEED * w * s])


def terms(t, q, qd):
    M, c, g = ROBOT.dynamics(q, qd)
    Minv = inv(M)
    J = ROBOT.J(q)
    n = vadd(c, g)
    tauN = vsub(g, vscale(ALPHA / 2, matvec(M, qd)))                          # (19)
    p_d, pd_d, pdd_d = circle(t)
    ydd = vadd(pdd_d, vadd(vscale(KD, vsub(pd_d, matvec(J, qd))), vscale(KP, vsub(p_d, ROBOT.fk(q)))))
    A = matmul(J, Minv)
    b = vadd(vsub(ydd, ROBOT.Jdot_qd(q, qd)), matvec(A, n))                    # (25)
    return dict(M=M, Minv=Minv, J=J, n=n, tauN=tauN, ydd=ydd, A=A, b=b)


def torque_kkt(T, variant):
    """The weighted least-distance torque: W^-1 = M^2 (H2), I (H1), M (H3)."""
    Winv = {"23": matmul(T["M"], T["M"]), "26": eye(3), "28": T["M"]}[variant]
    return weighted_min_norm(T["A"], T["b"], T["tauN"], Winv)


def torque_seed(T, variant):
    """The seed's boxed (23), (26), (28), all of the form tau_N + X (b - A tau_N)."""
    r = vsub(T["b"], matvec(T["A"], T["tauN"]))
    J, M, Minv = T["J"], T["M"], T["Minv"]
    if variant == "23":
        X = matmul(M, pinv_full_row_rank(J))
    elif variant == "26":
        X = pinv_full_row_rank(T["A"])
    else:
        X = matmul(transpose(J), inv(matmul(matmul(J, Minv), transpose(J))))
    return vadd(T["tauN"], matvec(X, r))


def costs(T, tau):
    """H1 = 1/2 |d|^2, H2 = 1/2 d^T M^-2 d, H3 = 1/2 d^T M^-1 d with d = tau - tau_N."""
    d = vsub(tau, T["tauN"])
    Md = matvec(T["Minv"], d)
    return 0.5 * dot(d, d), 0.5 * dot(Md, Md), 0.5 * dot(d, Md)


def closed_loop(variant):
    def f(t, x):
        q, qd = x[:3], x[3:]
        T = terms(t, q, qd)
        qdd = matvec(T["Minv"], vsub(torque_kkt(T, variant), T["n"]))
        return qd + qdd
    return f


def energy_at(variant, t_end, h):
    x = rk4(closed_loop(variant), Q0 + QD0, t_end, h)
    p_d = circle(t_end)[0]
    return ROBOT.kinetic(x[:3], x[3:]), norm(vsub(p_d, ROBOT.fk(x[:3])))


def christoffel_check(q, qd, h=1e-6):
    """c(q, q') against C q' from the Christoffel symbols of M (central differences); and the one-pass
    dynamics() against M(), c(), g()."""
    dM = []
    for k in range(3):
        qp, qm = list(q), list(q)
        qp[k] += h
        qm[k] -= h
        Mp, Mm = ROBOT.M(qp), ROBOT.M(qm)
        dM.append([[(Mp[i][j] - Mm[i][j]) / (2 * h) for j in range(3)] for i in range(3)])
    cq = [sum((dM[k][i][j] - 0.5 * dM[i][j][k]) * qd[j] * qd[k] for j in range(3) for k in range(3))
          for i in range(3)]
    M1, c1, g1 = ROBOT.dynamics(q, qd)
    same = max(abs(x - y) for r1, r2 in zip(M1, ROBOT.M(q)) for x, y in zip(r1, r2))
    same = max(same, norm(vsub(c1, ROBOT.c(q, qd))), norm(vsub(g1, ROBOT.g(q))))
    return max(norm(vsub(cq, ROBOT.c(q, qd))), same)


def main():
    rep = Report("task_priority_energy: derived vs scenarios/task_priority_energy/task_priority_energy_test.cc")
    T0 = terms(0.0, Q0, QD0)
    tau = {v: torque_kkt(T0, v) for v in VARIANTS}
    seed_gap = max(norm(vsub(tau[v], torque_seed(T0, v))) for v in VARIANTS)
    H = {v: costs(T0, tau[v]) for v in VARIANTS}                 # (H1, H2, H3) of each variant

    rep.near("cost_H1[1]: H1 of (26)", H["26"][0], 30.959637370323414, 1e-9)
    rep.near("cost_H2[0]: H2 of (23)", H["23"][1], 145.2221457523855, 1e-8)
    rep.near("cost_H3[2]: H3 of (28)", H["28"][2], 56.01869164816198, 1e-9)
    own = {0: "26", 1: "23", 2: "28"}                             # H1 -> (26), H2 -> (23), H3 -> (28)
    for k in range(3):
        for v in VARIANTS:
            if v != own[k]:
                rep.above("H%d of (%s) > 1.1 x H%d of (%s)" % (k + 1, v, k + 1, own[k]), H[v][k], 1.1 * H[own[k]][k])
    expect_tau = {"23": [10.60262614906739, 1.810526422207797, -3.01950059286375],
                  "26": [39.21936726267088, 10.53648219638642, -1.5141547110638323],
                  "28": [18.57984437633622, 4.242978572359494, -2.599869560840684]}
    for v in VARIANTS:
        for j in range(3):
            rep.near("tau(0) of (%s) [%d]" % (v, j), tau[v][j], expect_tau[v][j], 1e-9)
    acc_err = 0.0
    for v in VARIANTS:                                            # realized task acceleration at t = 0
        qdd = matvec(T0["Minv"], vsub(tau[v], T0["n"]))
        acc = vadd(matvec(T0["J"], qdd), ROBOT.Jdot_qd(Q0, QD0))
        acc_err = max(acc_err, norm(vsub(acc, T0["ydd"])))
    rep.below("task_acc_err_max (t = 0, all variants)", acc_err, 1e-11)

    # e'' + KD e' + KP e = 0 with e(0) = 0 and KD^2 = 4 KP (critical): e(t) = e'(0) t exp(-KD t / 2).
    ed0 = vsub(circle(0.0)[1], matvec(T0["J"], QD0))
    rep.below("e_final = |e'(0)| 3 exp(-30) (closed form)", norm(ed0) * 3 * math.exp(-KD / 2 * 3), 2e-12)

    # Kinetic energy at t = 3 s: RK4 at 1 ms, with RK4 at 2 ms for an error estimate (h^4 scaling).
    expect_T3 = {"23": 0.12995572089008334, "26": 0.39421736458382794, "28": 0.05449641929040799}
    for v in VARIANTS:
        E1, e1 = energy_at(v, 3.0, 1e-3)
        E2, _ = energy_at(v, 3.0, 2e-3)
        rep.near("T(3 s) of (%s), RK4 1 ms" % v, E1, expect_T3[v], 1e-8)
        rep.near("T(3 s) of (%s), Richardson E1 + (E1 - E2)/15" % v, E1 + (E1 - E2) / 15, expect_T3[v], 1e-8)
        rep.info("|e(3 s)| of (%s), RK4 1 ms [m]" % v, e1)

    rep.below("KKT torques vs the seed's boxed (23), (26), (28), max |diff| [N m]", seed_gap, 1e-10)
    rep.below("c(q, q') vs Christoffel symbols of M (central differences)", christoffel_check(Q0, QD0), 1e-7)
    rep.info("e'(0) = p_d'(0) - J q'0 [m/s]", ed0)
    rep.info("T(0) [J]", ROBOT.kinetic(Q0, QD0))
    rep.info("costs (H1, H2, H3) of (23), (26), (28)", [H[v] for v in VARIANTS])
    rep.finish()


if __name__ == "__main__":
    main()
