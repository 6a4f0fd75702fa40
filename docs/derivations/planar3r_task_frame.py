#!/usr/bin/env python3
"""planar3r_task_frame (seed 002 ex. 3): gains from the requirement, q'(0) from q0, the task-frame
error at the start and the error ratio at T/2 (closed form and an RK4 integration of the
kinematic closed loop), for the defaults and for q0 = (0.3, -0.4, 1.2), T = 6 s.

Exercise data (defaults): l = 2 m, p_i = (4, 2), p_f = (-2, 4) m, T = 4 s, rest-to-rest timing
continuous up to the acceleration (quintic s(t) = 6 tau^5 - 15 tau^4 + 10 tau^3), q0 = (-pi/2, 0, pi/2);
requirements: e_n decays 3 times faster than e_t (k_ratio = 3), ||e(T/2)|| <= ||e(0)|| / 10
(reduction = 10). Test file: scenarios/planar3r_task_frame/planar3r_task_frame_test.cc.
"""
import math
import sys

sys.dont_write_bytecode = True
from common import (Report, diag, matmul, matvec, transpose, pinv_full_row_rank, vadd, vsub,
                    vscale, norm, rk4)  # noqa: E402


def fk(q, l):
    a1, a12, a123 = q[0], q[0] + q[1], q[0] + q[1] + q[2]
    return [l * (math.cos(a1) + math.cos(a12) + math.cos(a123)),
            l * (math.sin(a1) + math.sin(a12) + math.sin(a123))]


def jac(q, l):
    a = [q[0], q[0] + q[1], q[0] + q[1] + q[2]]
    # column j: sum over links k >= j of d(l (cos a_k, sin a_k)) / d q_j
    return [[-l * sum(math.sin(a[k]) for k in range(j, 3)) for j in range(3)],
            [l * sum(math.cos(a[k]) for k in range(j, 3)) for j in range(3)]]


def quintic(t, T):
    """s(t) and s'(t) of the rest-to-rest quintic on [0, T] (held at 1 after T)."""
    if t >= T:
        return 1.0, 0.0
    x = t / T
    return 6 * x ** 5 - 15 * x ** 4 + 10 * x ** 3, (30 * x ** 4 - 60 * x ** 3 + 30 * x ** 2) / T


class Design:
    def __init__(self, l, pi, pf, T, reduction=10.0, k_ratio=3.0):
        self.l, self.pi, self.pf, self.T = l, pi, pf, T
        # Requirement 4 for every initial error: with k_n >= k_t the slowest decay is the tangential
        # one, ||e(t)|| <= exp(-k_t t) ||e(0)||, so exp(-k_t T/2) = 1/reduction is the least gain.
        self.k_t = math.log(reduction) / (T / 2)
        self.k_n = k_ratio * self.k_t
        d = vsub(pf, pi)
        xt = vscale(1 / norm(d), d)
        yt = [-xt[1], xt[0]]
        self.R = [[xt[0], yt[0]], [xt[1], yt[1]]]                 # 0R_t = (x_t y_t)
        self.G = matmul(matmul(self.R, diag([self.k_t, self.k_n])), transpose(self.R))  # R K R^T

    def pd(self, t):
        s, sd = quintic(t, self.T)
        d = vsub(self.pf, self.pi)
        return vadd(self.pi, vscale(s, d)), vscale(sd, d)

    def qdot(self, t, q):
        """Law (8): q' = J# (p'_d + R K R^T e), e = p_d - f(q)."""
        p_d, pd_dot = self.pd(t)
        e = vsub(p_d, fk(q, self.l))
        return matvec(pinv_full_row_rank(jac(q, self.l)), vadd(pd_dot, matvec(self.G, e)))

    def e_task(self, q, t=0.0):
        return matvec(transpose(self.R), vsub(self.pd(t)[0], fk(q, self.l)))

    def ratio_closed_form(self, q0):
        """||e(T/2)|| / ||e(0)|| from e_t(t) = e_t(0) exp(-k_t t), e_n(t) = e_n(0) exp(-k_n t)."""
        et, en = self.e_task(q0)
        th = self.T / 2
        return math.hypot(et * math.exp(-self.k_t * th), en * math.exp(-self.k_n * th)) / math.hypot(et, en)

    def ratio_rk4(self, q0, h=1e-3):
        q = rk4(self.qdot, q0, self.T / 2, h)
        return norm(vsub(self.pd(self.T / 2)[0], fk(q, self.l))) / norm(vsub(self.pd(0)[0], fk(q0, self.l)))

    def max_err_rk4(self, q0, h=1e-3):
        worst = [0.0]

        def obs(t, q):
            worst[0] = max(worst[0], norm(vsub(self.pd(t)[0], fk(q, self.l))))
        rk4(self.qdot, q0, self.T, h, obs)
        return worst[0]


def main():
    rep = Report("planar3r_task_frame: derived vs scenarios/planar3r_task_frame/planar3r_task_frame_test.cc")
    D = Design(2.0, [4.0, 2.0], [-2.0, 4.0], 4.0)
    q0 = [-math.pi / 2, 0.0, math.pi / 2]
    rep.near("k_t", D.k_t, 0.5 * math.log(10.0), 1e-15)
    rep.near("k_n", D.k_n, 1.5 * math.log(10.0), 1e-15)
    qd0 = D.qdot(0.0, q0)
    k = 0.5 * math.log(10.0)
    rep.near("qd0[0]", qd0[0], 0.0, 1e-12)
    rep.near("qd0[1]", qd0[1], 3 * k, 1e-12)
    rep.near("qd0[2]", qd0[2], 6 * k, 1e-12)
    rep.near("e0_task[1] (e_n)", D.e_task(q0)[1], -math.sqrt(40.0), 1e-12)
    rep.near("err_ratio_half (closed form)", D.ratio_closed_form(q0), 1e-3, 1e-9)
    rep.near("err_ratio_half (RK4 of law (8), h = 1 ms)", D.ratio_rk4(q0), 1e-3, 1e-9)
    q0e = [0.0, 0.0, math.pi / 2]                    # f(q0e) = p_i: the seed's matched start
    rep.below("max_err_matched (RK4 from q0e = (0, 0, pi/2))", D.max_err_rk4(q0e), 1e-10)
    rep.info("e0_task at q0 (e_t, e_n) [m]", D.e_task(q0))
    rep.info("R K R^T", D.G)

    # --set q0=0.3,-0.4,1.2 --set T=6 --duration 6
    D6 = Design(2.0, [4.0, 2.0], [-2.0, 4.0], 6.0)
    q0b = [0.3, -0.4, 1.2]
    et = D6.e_task(q0b)
    rep.near("e0_task[0] (q0=0.3,-0.4,1.2, T=6)", et[0], 0.7114594594782, 1e-11)
    rep.near("e0_task[1] (q0=0.3,-0.4,1.2, T=6)", et[1], 0.4203421062157, 1e-11)
    rep.near("err_ratio_half (T=6, closed form)", D6.ratio_closed_form(q0b), 0.0860976404236, 1e-9)
    rep.near("err_ratio_half (T=6, RK4)", D6.ratio_rk4(q0b), 0.0860976404236, 1e-9)
    rep.finish()


if __name__ == "__main__":
    main()
