#!/usr/bin/env python3
"""mass_pulley_pid (seed 000 ex. 3): the closed loop's dominant pole, which the envelope_rate check
compares with the simulation's decay rate.

Exercise / SCENARIOS.md data: B = 2 kg on the table, M = 1 kg hanging, a rigid cable; PID on theta
with KP = 60 N/m, KD = 20 N s/m, KI = 30 N/(m s). With the integral z of the error, the loop is
(B + M) theta''' + KD theta'' + KP theta' + KI theta = KI theta_d (gravity M g0 enters as a constant
the integral balances), so its poles are the roots of (B + M) s^3 + KD s^2 + KP s + KI.
Test file: scenarios/mass_pulley_pid/mass_pulley_pid_test.cc (DefaultValues).
"""
import sys

sys.dont_write_bytecode = True
from common import Report  # noqa: E402

B, M, KP, KD, KI = 2.0, 1.0, 60.0, 20.0, 30.0


def p(s):
    return ((B + M) * s + KD) * s * s + KP * s + KI


def real_root():
    """The cubic's real root by bisection: p(-1) < 0 < p(0) for these gains (p increases)."""
    lo, hi = -1.0, 0.0
    assert p(lo) < 0 < p(hi)
    for _ in range(200):
        mid = (lo + hi) / 2
        (lo, hi) = (mid, hi) if p(mid) < 0 else (lo, mid)
    return (lo + hi) / 2


def main():
    rep = Report("mass_pulley_pid: derived vs scenarios/mass_pulley_pid/mass_pulley_pid_test.cc")
    r = real_root()
    # The other two roots from the quadratic left after dividing out (s - r).
    a, b = B + M, KD + (B + M) * r
    c = KP + b * r
    disc = b * b - 4 * a * c
    rep.near("envelope_rate = dominant real root [1/s]", r, -0.6141414689, 1e-9)
    rep.info("the complex pair: real part, discriminant (< 0: complex)", (-b / (2 * a), disc))
    rep.below("Re(pair) - r: the pair decays faster than the real root (dominance)", -b / (2 * a) - r, 0)
    rep.finish()


if __name__ == "__main__":
    main()
