#!/usr/bin/env python3
"""ft_contact (seed 003 ex. 1): the wrench a contact produces at the F/T sensor, the minimum-norm
point of the line of action, the contact point on a face, a push rule's choice of face, the weight
the tare removes, and the first-order spread of the estimate under sensor noise.

Exercise / SCENARIOS.md data: link L = 1 m, square section D = 0.2 m, occupying
[-D/2, D/2] x [-D/2, D/2] x [0, L] in the sensor frame (z along the link, models/ft_link.xml);
contact force f_c = (1, 2, 1) N at p_c = (0.05, 0.1, 0.6) m on the upper face y = D/2; link mass
2 kg (model), g0 = 9.81 m/s^2. Test file: scenarios/ft_contact/ft_contact_test.cc.
"""
import math
import sys
from fractions import Fraction as Fr

sys.dont_write_bytecode = True
from common import Report, cross, dot, vadd, vsub, vscale, norm, complex_step_jacobian  # noqa: E402

L, D = Fr(1), Fr(1, 5)

# The six faces: (name, axis index, coordinate of the plane, outward normal sign)
FACES = [("+x", 0, D / 2, 1), ("-x", 0, -D / 2, -1), ("+y", 1, D / 2, 1), ("-y", 1, -D / 2, -1),
         ("+z", 2, L, 1), ("-z", 2, Fr(0), -1)]


def wrench(f_c, p_c):
    """Eqs. (6)-(7): f_s = f_c, mu_s = p_c x f_c (wrench the link transmits, about the sensor origin)."""
    return list(f_c), cross(p_c, f_c)


def r_min(f, mu):
    """Minimum-norm solution of r x f = mu: r orthogonal to f, and f x (r x f) = |f|^2 r - (f.r) f
    gives r = (f x mu) / |f|^2 (the seed's eq. (10), S(f) mu / |f|^2)."""
    return vscale(1 / dot(f, f), cross(f, mu))


def on_face(p, tol=1e-12):
    return (abs(p[0]) <= D / 2 + tol and abs(p[1]) <= D / 2 + tol and -tol <= p[2] <= L + tol)


def intersect(f, mu, face):
    """Point of the line p(lambda) = r_min + lambda f on the plane of `face`, with lambda."""
    _, ax, c, _ = [F for F in FACES if F[0] == face][0]
    r = r_min(f, mu)
    lam = (c - r[ax]) / f[ax]
    return vadd(r, vscale(lam, f)), lam


def push_face(f, mu):
    """A push rule: a contact can only push, so the force points into the link where it acts: the
    face where the line of action enters the box (f . n_out < 0), i.e. the crossing of least lambda."""
    best = None
    for name, ax, c, sgn in FACES:
        if f[ax] == 0:
            continue
        p, lam = intersect(f, mu, name)
        if on_face(p) and f[ax] * sgn < 0 and (best is None or lam < best[2]):
            best = (name, p, lam)
    return best


def main():
    rep = Report("ft_contact: derived vs scenarios/ft_contact/ft_contact_test.cc")
    f_c = [Fr(1), Fr(2), Fr(1)]
    p_c = [Fr(1, 20), Fr(1, 10), Fr(3, 5)]
    f_s, mu_s = wrench(f_c, p_c)                                   # exact fractions
    r = r_min(f_s, mu_s)
    p_est, lam = intersect(f_s, mu_s, "+y")                         # the exercise's prior: upper face
    exp_f, exp_mu = [1, 2, 1], [-1.1, 0.55, 0]
    exp_r, exp_p = [-11.0 / 120, -11.0 / 60, 11.0 / 24], [0.05, 0.1, 0.6]
    for i in range(3):
        rep.near("f_s[%d]" % i, float(f_s[i]), exp_f[i], 1e-12)
        rep.near("mu_s[%d]" % i, float(mu_s[i]), exp_mu[i], 1e-12)
        rep.near("r_min[%d]" % i, float(r[i]), exp_r[i], 1e-12)
        rep.near("p_c_est[%d]" % i, float(p_est[i]), exp_p[i], 1e-12)
    rep.near("r_min_norm", math.sqrt(dot(r, r)), 0.502079011046402, 1e-12)
    rep.near("lambda_c", float(lam), 17.0 / 120, 1e-12)
    rep.below("p_c_err", float(norm(vsub(p_est, p_c))), 1e-12)
    m_link, g0 = 2.0, 9.81
    # The link's weight, an external force on it along -z (the link stands along the sensor's z):
    # in the exercise's convention (f_s = the external forces on the link) the tare reads (0, 0, -m g0).
    rep.near("tare_force[2]", -m_link * g0, -19.62, 1e-9)
    rep.info("r_min exact [m]", [str(x) for x in r])
    rep.info("lambda_c exact [m/N]", str(lam))
    rep.info("f_s . n_out on +y (a positive value pulls)", str(f_s[1]))

    # Other faces, forces and points: the recovered point is the applied one.
    cases = [([0, 0, -5], [Fr(1, 50), Fr(-3, 100), Fr(1)], "+z"),
             ([-3, Fr(1, 2), Fr(1, 5)], [Fr(1, 10), Fr(1, 20), Fr(3, 10)], "auto"),
             ([0, 1, 0], [Fr(1, 25), Fr(-1, 10), Fr(3, 4)], "-y"),
             ([0, 1, 0], [Fr(1, 25), Fr(-1, 10), Fr(3, 4)], "auto (g0=0: no weight to tare)")]
    for f, p, face in cases:
        f = [Fr(x) for x in f]
        fs, mus = wrench(f, p)
        est = push_face(fs, mus)[1] if face.startswith("auto") else intersect(fs, mus, face)[0]
        for i in range(3):
            rep.near("p_c_est[%d] f=%s face=%s" % (i, ",".join(str(x) for x in f), face.split()[0]),
                     float(est[i]), float(p[i]), 1e-12)

    # The push rule on the exercise's (pulling) force finds the lower face.
    name, p_low, _ = push_face(f_s, mu_s)
    rep.same("face=auto: face", name, "-y")
    rep.near("face=auto: p_c_err", math.sqrt(dot(vsub(p_low, p_c), vsub(p_low, p_c))), 0.244948974278318, 1e-12)
    rep.info("face=auto: entry point [m]", [str(x) for x in p_low])

    # Noise: i.i.d. sigma on each of the six wrench components; to first order the estimate on the
    # face y = D/2 spreads by sigma ||dp/dw||_F (w = (f_s, mu_s)). The Jacobian by the complex step.
    def estimate(w):
        f, mu = w[:3], w[3:]
        ff = sum(x * x for x in f)
        r_ = [(f[1] * mu[2] - f[2] * mu[1]) / ff, (f[2] * mu[0] - f[0] * mu[2]) / ff,
              (f[0] * mu[1] - f[1] * mu[0]) / ff]
        lam_ = (float(D / 2) - r_[1]) / f[1]            # the plane y = D/2
        return [r_[i] + lam_ * f[i] for i in range(3)]
    G = complex_step_jacobian(estimate, [float(x) for x in f_s + mu_s])
    frob = math.sqrt(sum(g * g for row in G for g in row))
    sigma = 0.01
    rep.near("noise=0.01: p_c_spread_rms_predicted", sigma * frob, 0.00719205773367014, 1e-8)
    rep.near("noise=0.01: p_c_spread_rms (statistical tol)", sigma * frob, 0.00719205773367014, 0.0007)
    rep.info("||dp/dw||_F [m per unit noise]", frob)
    rep.finish()


if __name__ == "__main__":
    main()
