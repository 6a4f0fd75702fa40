#!/usr/bin/env python3
"""rp_min_time (seed 002 ex. 2): minimum-time coordinated rest-to-rest joint trajectory of the RP
robot p = q2 (cos q1, sin q1) under joint velocity/acceleration bounds; the path's largest distance
from the segment p_i p_f, the manipulability range, and the end point reached from an offset start.

Exercise data (defaults): p_i = (4, 3), p_f = (-1, 1) m, Vmax = (2 rad/s, 2.5 m/s),
Amax = (3 rad/s^2, 1.5 m/s^2). Second data set of the test: p_i = (1, 2), p_f = (3, -1),
Vmax = (1, 1), Amax = (2, 0.5). Test file: scenarios/rp_min_time/rp_min_time_test.cc.
"""
import math
import sys

sys.dont_write_bytecode = True
from common import Report, golden_max, det, matmul, transpose, rk4  # noqa: E402


def ik(p):
    """The inverse solution with q2 > 0: q1 = atan2(py, px), q2 = |p|."""
    return [math.atan2(p[1], p[0]), math.hypot(p[0], p[1])]


def fk(q):
    return [q[1] * math.cos(q[0]), q[1] * math.sin(q[0])]


class RestToRest:
    """Minimum-time profile of one joint over a distance dq with bounds V, A: trapezoidal velocity
    (bang-coast-bang) when |dq| > V^2 / A, triangular (bang-bang) otherwise; then slowed to a longer
    time T by uniform time scaling s(t) = s_min(t / k), k = T / T_min (velocity / k, acceleration / k^2)."""

    def __init__(self, dq, V, A):
        self.dq, self.V, self.A = dq, V, A
        d = abs(dq)
        if d > V * V / A:
            self.profile = "bang-coast-bang"
            self.Ta = V / A
            self.T_min = d / V + V / A
            self.Vpeak = V
        else:
            self.profile = "bang-bang"
            self.Ta = math.sqrt(d / A)
            self.T_min = 2 * self.Ta
            self.Vpeak = A * self.Ta
        self.k = 1.0

    def set_time(self, T):
        self.k = T / self.T_min

    def pos(self, t):
        """Travelled fraction times dq at time t of the scaled profile."""
        tau = min(max(t / self.k, 0.0), self.T_min)          # time of the unscaled profile
        A, Ta, Vp, Tm = self.A, self.Ta, self.Vpeak, self.T_min
        if tau <= Ta:
            s = 0.5 * A * tau * tau
        elif tau <= Tm - Ta:
            s = 0.5 * A * Ta * Ta + Vp * (tau - Ta)
        else:
            s = abs(self.dq) - 0.5 * A * (Tm - tau) ** 2
        return math.copysign(s, self.dq)

    def vel(self, t):
        tau = t / self.k
        if tau <= 0 or tau >= self.T_min:
            return 0.0
        A, Ta, Vp, Tm = self.A, self.Ta, self.Vpeak, self.T_min
        v = A * tau if tau <= Ta else (Vp if tau <= Tm - Ta else A * (Tm - tau))
        return math.copysign(v / self.k, self.dq)


def plan(pi, pf, Vmax, Amax):
    qi, qf = ik(pi), ik(pf)
    joints = [RestToRest(qf[j] - qi[j], Vmax[j], Amax[j]) for j in range(2)]
    T = max(j.T_min for j in joints)                          # the slowest joint sets T
    T_joint = [j.T_min for j in joints]
    for j in joints:
        j.set_time(T)
    q = lambda t: [qi[j] + joints[j].pos(t) for j in range(2)]
    return qi, qf, joints, T, T_joint, q


def line_deviation(pi, pf, q, T):
    """Largest distance of f(q(t)), t in [0, T], from the segment p_i p_f (sampled, then refined by a
    golden-section search around the best sample)."""
    d = [pf[0] - pi[0], pf[1] - pi[1]]
    L2 = d[0] ** 2 + d[1] ** 2

    def dist(t):
        p = fk(q(t))
        s = min(max(((p[0] - pi[0]) * d[0] + (p[1] - pi[1]) * d[1]) / L2, 0.0), 1.0)
        return math.hypot(p[0] - pi[0] - s * d[0], p[1] - pi[1] - s * d[1])
    n = 2000
    k = max(range(n + 1), key=lambda i: dist(i * T / n))
    t = golden_max(dist, max(0.0, (k - 1) * T / n), min(T, (k + 1) * T / n))
    return dist(t), t


def manipulability(q):
    """w = sqrt(det(J J^T)) with J = ((-q2 s1, c1), (q2 c1, s1))."""
    J = [[-q[1] * math.sin(q[0]), math.cos(q[0])], [q[1] * math.cos(q[0]), math.sin(q[0])]]
    return math.sqrt(det(matmul(J, transpose(J))))


def main():
    rep = Report("rp_min_time: derived vs scenarios/rp_min_time/rp_min_time_test.cc")
    pi, pf, Vmax, Amax = [4.0, 3.0], [-1.0, 1.0], [2.0, 2.5], [3.0, 1.5]
    qi, qf, joints, T, T_joint, q = plan(pi, pf, Vmax, Amax)
    k1 = joints[0].k
    rep.near("T", T, 3.092264084, 1e-9)
    rep.near("T_joint[0]", T_joint[0], 1.523013357, 1e-9)
    rep.near("scale[0] = T / T_1", k1, 2.030359136, 1e-9)
    rep.near("V1_bar = Vmax1 / k", Vmax[0] / k1, 0.9850474059, 1e-9)
    rep.near("A1_bar = Amax1 / k^2", Amax[0] / k1 ** 2, 0.7277387940, 1e-8)
    # Joint 2 sets T (k = 1) and runs bang-bang: its peak speed |dq_2| / T_a,2 = A_2 T_a,2.
    rep.near("V_bar[1] = |dq2| / Ta2 (bang-bang)", abs(joints[1].dq) / joints[1].Ta / joints[1].k, 2.3191980632, 1e-9)
    rep.same("profile[0]", joints[0].profile, "bang-coast-bang")
    rep.same("profile[1]", joints[1].profile, "bang-bang")
    dev, t_dev = line_deviation(pi, pf, q, T)
    rep.near("max_line_deviation", dev, 1.626203020, 1e-5)
    ws = [manipulability(q(i * T / 4000)) for i in range(4001)]
    rep.near("manip_min", min(ws), math.sqrt(2.0), 1e-9)
    rep.near("manip_max", max(ws), 5.0, 1e-9)
    rep.info("q_i, q_f", (qi, qf))
    rep.info("T_joint", T_joint)
    rep.info("largest deviation at t [s]", t_dev)
    rep.info("p at the joint midpoint q_m = (q_i + q_f)/2", fk([(a + b) / 2 for a, b in zip(qi, qf)]))

    # --set Pi=1,2 --set Pf=3,-1 --set Vmax=1,1 --set Amax=2,0.5
    pi2, pf2 = [1.0, 2.0], [3.0, -1.0]
    qi2, qf2, j2, T2, Tj2, q2 = plan(pi2, pf2, [1.0, 1.0], [2.0, 0.5])
    rep.near("set 2: T", T2, 2.722072273, 1e-9)
    rep.near("set 2: scale[0]", j2[0].k, 1.411204988, 1e-9)
    rep.near("set 2: A1_bar", 2.0 / j2[0].k ** 2, 1.004268383, 1e-8)
    rep.near("set 2: max_line_deviation", line_deviation(pi2, pf2, q2, T2)[0], 0.7280161274, 1e-5)

    # --set q0=0.7,4.8 --set k=10 --duration 5: joint-space tracking q' = q'_d + k (q_d - q); the
    # offset decays as exp(-k t) (e^-50 at 5 s), so the tip ends at f(q_f) = p_f.
    qd = lambda t: [joints[j].vel(t) for j in range(2)]
    qfin = rk4(lambda t, x: [qd(t)[j] + 10.0 * (q(t)[j] - x[j]) for j in range(2)], [0.7, 4.8], 5.0, 1e-3)
    pfin = fk(qfin)
    rep.near("offset start: p_final[0]", pfin[0], -1.0, 1e-6)
    rep.near("offset start: p_final[1]", pfin[1], 1.0, 1e-6)
    rep.finish()


if __name__ == "__main__":
    main()
