#!/usr/bin/env python3
"""elastic_joint_energy (seed 003 ex. 2c): the total kinetic energy T_tot(0) and the torque of
eq. (33) at the default start, derived from the reduced elastic-joint model (3)-(4); then the exact
law integrated (RK4) to see when the motor speed first falls below dls_speed and that T_tot decays
as exp(-beta t) meanwhile.

Model (SCENARIOS.md, models/elastic_joint_2r.xml): 2R in a vertical plane, links 1 m, 1 kg uniform
thin rods (I = m L^2/12 = 0.0833333 kg m^2 about the centre), gravity 9.81 m/s^2 along
-y of the robot plane, motor inertias M_m = diag(0.05, 0.05) kg m^2, K = 100 N m/rad per joint,
beta = 3 1/s, dls_speed = 1 rad/s. Start (docs/seed-errata.md, 003 ex. 2c): q = (0.3, -0.5),
theta = (0.4, -0.4) rad, q' = (1, -1), theta' = (2, -2) rad/s.
Link side   M(q) q'' + c(q, q') + g(q) + K (q - theta) = 0                         (3)
Motor side  M_m theta'' + K (theta - q) = tau                                       (4)
Test file: scenarios/elastic_joint_energy/elastic_joint_energy_test.cc.
"""
import math
import sys

sys.dont_write_bytecode = True
from common import Report, uniform_rods, matvec, solve, dot, vsub, vadd, vscale, rk4_step  # noqa: E402

ROBOT = uniform_rods(2)
MM = [0.05, 0.05]          # motor inertias [kg m^2]
K = [100.0, 100.0]         # joint stiffness [N m / rad]


def T_tot(x):
    q, th, qd, thd = x[0:2], x[2:4], x[4:6], x[6:8]
    return ROBOT.kinetic(q, qd) + 0.5 * sum(m * w * w for m, w in zip(MM, thd))


def tau_33(x, beta):
    """Eq. (33): tau = tau_J - (beta/2) M_m theta' - theta'/|theta'|^2 q'^T (tau_J - g + (beta/2) M q'),
    tau_J = K (theta - q) (30). From (31), T_tot' = q'^T (tau_J - g) + theta'^T (tau - tau_J)."""
    q, th, qd, thd = x[0:2], x[2:4], x[4:6], x[6:8]
    tauJ = [k * (b - a) for k, a, b in zip(K, q, th)]
    S = dot(qd, vadd(vsub(tauJ, ROBOT.g(q)), vscale(beta / 2, matvec(ROBOT.M(q), qd))))
    n2 = dot(thd, thd)
    return [tj - beta / 2 * m * w - w / n2 * S for tj, m, w in zip(tauJ, MM, thd)]


def Tdot_tot(x, tau):
    """Eq. (31): T_tot' = q'^T (tau_J - g(q)) + theta'^T (tau - tau_J)."""
    q, th, qd, thd = x[0:2], x[2:4], x[4:6], x[6:8]
    tauJ = [k * (b - a) for k, a, b in zip(K, q, th)]
    return dot(qd, vsub(tauJ, ROBOT.g(q))) + dot(thd, vsub(tau, tauJ))


def rhs(beta):
    def f(t, x):
        q, th, qd, thd = x[0:2], x[2:4], x[4:6], x[6:8]
        tauJ = [k * (b - a) for k, a, b in zip(K, q, th)]
        qdd = solve(ROBOT.M(q), vsub(vsub(tauJ, ROBOT.c(q, qd)), ROBOT.g(q)))     # (3)
        tau = tau_33(x, beta)
        thdd = [(u - tj) / m for u, tj, m in zip(tau, tauJ, MM)]                   # (4)
        return qd + thd + qdd + thdd
    return f


def main():
    rep = Report("elastic_joint_energy: derived vs scenarios/elastic_joint_energy/elastic_joint_energy_test.cc")
    beta, dls_speed = 3.0, 1.0
    x0 = [0.3, -0.5, 0.4, -0.4, 1.0, -1.0, 2.0, -2.0]
    T0 = T_tot(x0)
    rep.near("Ttot0", T0, 0.8666666666666669, 1e-12)
    tau0 = tau_33(x0, beta)
    rep.near("tau0[0] (eq. 33)", tau0[0], 12.864444109370826, 1e-9)
    rep.near("tau0[1] (eq. 33)", tau0[1], 7.135555890629177, 1e-9)
    rep.info("T_tot'(0) + beta T_tot(0) under (33) (should be 0)", Tdot_tot(x0, tau0) + beta * T0)

    # The exact law until |theta'| first drops below dls_speed: RK4 at 0.1 ms; T_tot against
    # T_tot(0) exp(-beta t) over that stretch (the scenario's decay check, ideally 0).
    f, x, t, h, dev = rhs(beta), list(x0), 0.0, 1e-4, 0.0
    while math.hypot(x[6], x[7]) >= dls_speed and t < 1.0:
        xn = rk4_step(f, t, x, h)
        if math.hypot(xn[6], xn[7]) < dls_speed:
            # locate the crossing inside the step by bisection on the step length
            lo, hi = 0.0, h
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                if math.hypot(*rk4_step(f, t, x, mid)[6:8]) >= dls_speed:
                    lo = mid
                else:
                    hi = mid
            t += lo
            break
        x, t = xn, t + h
        dev = max(dev, abs(T_tot(x) / (T0 * math.exp(-beta * t)) - 1))
    rep.above("dls_first_t > 0.03 (exact law, |theta'| = dls_speed)", t, 0.03)
    rep.below("dls_first_t < 0.2", t, 0.2)
    rep.below("max_rel_dev while (33) is exact (RK4, 0.1 ms)", dev, 1e-5)
    rep.info("dls_first_t [s]", t)
    rep.info("theta'1 + theta'2 there (the motors keep their direction)", x[6] + x[7])
    rep.finish()


if __name__ == "__main__":
    main()
