#!/usr/bin/env python3
"""planar2r_circle (seed 004 ex. 3): matched starts, their feed-forward q'(0), and q'(0) from
q_off with the error decaying in the frame that rotates with the circle.

Exercise data (defaults): L1 = L2 = 0.5 m, C0 = (0.2, 0.3) m, R = 0.15 m, v = 3 m/s clockwise
from P0 = C0 + (R, 0); q_off = (0, pi/6) rad; time constants tau_x = 0.1 s (tangent),
tau_y = 0.05 s (normal). Test file: scenarios/planar2r_circle/planar2r_circle_test.cc.
"""
import math
import sys

sys.dont_write_bytecode = True
from common import Report, inv, matmul, matvec, transpose, diag, vadd, vsub, cross  # noqa: E402


def fk(q, L1, L2):
    """End-effector position of the planar 2R."""
    return [L1 * math.cos(q[0]) + L2 * math.cos(q[0] + q[1]),
            L1 * math.sin(q[0]) + L2 * math.sin(q[0] + q[1])]


def jac(q, L1, L2):
    """J = d fk / dq (2 x 2)."""
    s1, c1 = math.sin(q[0]), math.cos(q[0])
    s12, c12 = math.sin(q[0] + q[1]), math.cos(q[0] + q[1])
    return [[-L1 * s1 - L2 * s12, -L2 * s12], [L1 * c1 + L2 * c12, L2 * c12]]


def ik_both(p, L1, L2):
    """Both inverse-kinematics solutions (law of cosines); 'up' is the one whose elbow lies on
    the left of (above) the line from the base to p."""
    c2 = (p[0] ** 2 + p[1] ** 2 - L1 ** 2 - L2 ** 2) / (2 * L1 * L2)
    sols = []
    for s2 in (math.sqrt(1 - c2 ** 2), -math.sqrt(1 - c2 ** 2)):
        q2 = math.atan2(s2, c2)
        q1 = math.atan2(p[1], p[0]) - math.atan2(L2 * s2, L1 + L2 * c2)
        sols.append([q1, q2])
    elbow = lambda q: [L1 * math.cos(q[0]), L1 * math.sin(q[0]), 0.0]
    up = [q for q in sols if cross([p[0], p[1], 0.0], elbow(q))[2] > 0][0]
    down = [q for q in sols if q is not up][0]
    return up, down


def circle(t, C0, R, v):
    """Clockwise circle from C0 + (R, 0) at constant speed v: p_d(t), with the polar angle
    phi = -v t / R (clockwise = decreasing angle). Works for complex t (complex-step)."""
    from cmath import cos, sin
    phi = -v * t / R
    return [C0[0] + R * cos(phi), C0[1] + R * sin(phi)]


def d_dt(fun, t, h=1e-30):
    """Time derivative of a vector function analytic in t, by the complex step."""
    return [z.imag / h for z in fun(t + 1j * h)]


def task_frame(t, C0, R, v):
    """R(t) = (x_r y_r): x_r the unit tangent along the motion, y_r = x_r turned by +90 deg
    (right-handed). Complex-safe so that R'(t) follows by the complex step."""
    import cmath
    phi = -v * t / R
    # d/dt (cos phi, sin phi) = phi' (-sin phi, cos phi), phi' = -v/R < 0: the tangent along the motion
    xr = [cmath.sin(phi), -cmath.cos(phi)]
    yr = [-xr[1], xr[0]]
    return [[xr[0], yr[0]], [xr[1], yr[1]]]


def derive(L1, L2, C0, R, v, tau_x, tau_y, q_off):
    P0 = [C0[0] + R, C0[1]]
    pd_dot0 = d_dt(lambda t: circle(t, C0, R, v), 0.0)           # p'_d(0), |p'_d| = v
    up, down = ik_both(P0, L1, L2)
    qd_up = matvec(inv(jac(up, L1, L2)), pd_dot0)                  # q' = J^-1 p'_d (matched start)
    qd_down = matvec(inv(jac(down, L1, L2)), pd_dot0)

    # Rotating-frame law: ask d/dt (R^T e) = -K R^T e with e = p_d - p, e' = p'_d - J q'.
    #   R'^T e + R^T e' = -K R^T e  =>  J q' = p'_d + (R K R^T + R R'^T) e
    # (R R'^T = -Omega with Omega = R' R^T skew).
    Rm = [[complex(x).real for x in r] for r in task_frame(0.0, C0, R, v)]
    flat = d_dt(lambda t: [x for r in task_frame(t, C0, R, v) for x in r], 0.0)
    Rdot = [flat[0:2], flat[2:4]]                                    # R'(0), by the complex step
    K = diag([1 / tau_x, 1 / tau_y])                                 # k = 1 / time constant
    G = matmul(matmul(Rm, K), transpose(Rm))                         # R K R^T
    RRdT = matmul(Rm, transpose(Rdot))                               # R R'^T
    gain = [[a + b for a, b in zip(r1, r2)] for r1, r2 in zip(G, RRdT)]
    e0 = vsub(P0, fk(q_off, L1, L2))
    qd_off = matvec(inv(jac(q_off, L1, L2)), vadd(pd_dot0, matvec(gain, e0)))
    # The seed's printed law (20) taken literally, for the record (docs/seed-errata.md #23, #26):
    # q' = J^-1 (p'_d + (S(omega) + R^T K R) e) with S = ((0, omega), (-omega, 0)), omega = v/R.
    w = v / R
    Gs = matmul(matmul(transpose(Rm), K), Rm)
    Ss = [[Gs[0][0], Gs[0][1] + w], [Gs[1][0] - w, Gs[1][1]]]
    qd_seed_law = matvec(inv(jac(q_off, L1, L2)), vadd(pd_dot0, matvec(Ss, e0)))
    return dict(qd_seed_law=qd_seed_law, P0=P0, pd_dot0=pd_dot0, up=up, down=down, qd_up=qd_up,
                qd_down=qd_down, e0=e0, e0_task=matvec(transpose(Rm), e0), R0=Rm, Rdot0=Rdot, RKRt=G,
                qd_off=qd_off)


def main():
    rep = Report("planar2r_circle: derived vs scenarios/planar2r_circle/planar2r_circle_test.cc")
    d = derive(0.5, 0.5, [0.2, 0.3], 0.15, 3.0, 0.1, 0.05, [0.0, math.pi / 6])
    rep.near("q0_up[0]", d["up"][0], 1.8003265095, 1e-9)
    rep.near("q0_up[1]", d["up"][1], -2.1834004748, 1e-9)
    rep.near("qd0_up[0]", d["qd_up"][0], -2.741100077721, 1e-9)
    rep.near("qd0_up[1]", d["qd_up"][1], -4.400152785735, 1e-9)
    rep.near("qd0_down[0]", d["qd_down"][0], -7.141252863456, 1e-9)
    rep.near("qd0_down[1]", d["qd_down"][1], 4.400152785735, 1e-9)
    rep.near("qd0[0] (q_off)", d["qd_off"][0], -72.17691453624, 1e-8)
    rep.near("qd0[1] (q_off)", d["qd_off"][1], 122.8179306876, 1e-8)
    rep.info("q0_down", d["down"])
    rep.info("p'_d(0) [m/s]", d["pd_dot0"])
    rep.info("e0 = P0 - f(q_off) [m]", d["e0"])
    rep.info("R(0) = (x_r y_r)", d["R0"])
    rep.info("R K R^T at t = 0", d["RKRt"])
    rep.info("q'(0) of the seed's printed law (20) taken literally (seed prints 20.2224, -22.4186)", d["qd_seed_law"])

    # --set v=1 --set R=0.1 --set tau_x=0.2 --set tau_y=0.1 (C0, L1, L2, q_off at their defaults)
    d2 = derive(0.5, 0.5, [0.2, 0.3], 0.1, 1.0, 0.2, 0.1, [0.0, math.pi / 6])
    rep.near("qd0[0] (v=1, R=0.1, tau=0.2/0.1)", d2["qd_off"][0], -37.82050807569, 1e-8)
    rep.near("qd0[1] (v=1, R=0.1, tau=0.2/0.1)", d2["qd_off"][1], 65.14101615138, 1e-8)
    rep.finish()


if __name__ == "__main__":
    main()
