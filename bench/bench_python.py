"""The Python module's costs (docs/user/python.md), on this machine:
  1. robosim's overhead per evaluation of a Python controller: the same 30 s mass_pulley_pid run with
     a Python controller that reads q, q' and writes the command but computes nothing, against the
     C++ PID, per evaluation (RK4: four per step): the call, the GIL and the views, the user's
     arithmetic aside; and the same with docs/user/python.md's scalar PID;
  2. the wall time of a 30 s mass_pulley_pid run (its simulation, and the whole run with the reruns
     at dt/2 and dt/4 that size its checks' tolerances) with the C++ PID, the Python PID, and the same
     closed loop written in plain NumPy with SciPy's solve_ivp (RK45 with max_step = dt, logged at
     every step, as a student writes it today; the PID of docs/user/python.md's example, KP 80, KD 10, KI 40);
  3. two exercises on two threads against one after the other.
    PYTHONPATH=build/python python3 bench/bench_python.py
Each figure is the best of 3."""
import concurrent.futures
import os
import platform
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

import robosim  # noqa: E402

DURATION, DT = 30.0, 1e-3


def best(f, n=3):
    return min(f() for _ in range(n))


class Touch(robosim.Controller):
    """The call itself: reads q and q', writes the command, computes nothing."""
    def compute(self, obs, x, out):
        q, qd, command = obs.q, obs.qd, out.command
        command[0] = 0.0


class ScalarPid(robosim.Controller):
    """The PID of docs/user/python.md's example, as a student writes it: scalar arithmetic on the views."""
    def state(self):
        return [("z", "m s", "integral of the error")]

    def compute(self, obs, x, out):
        e = 0.5 - obs.q[0]
        out.command[0] = 80 * e - 10 * obs.qd[0] + 40 * x[0]
        out.state_dot[0] = e


def simulate_s(**kw):
    r = robosim.run("mass_pulley_pid", duration=DURATION, dt=DT, **kw)
    return r.summary["timing"]["simulate_s"], r.summary["steps"]


def whole_run_s(**kw):
    t = time.perf_counter()
    robosim.run("mass_pulley_pid", duration=DURATION, dt=DT, **kw)
    return time.perf_counter() - t


def scipy_loop_s():
    # The exercise's closed loop by hand: (B + M) theta'' = F + M g0, F = KP e - KD theta' + KI z, z' = e.
    p = {x["key"]: x["default"] for x in robosim.params("mass_pulley_pid")}
    B, M, g0 = (p[k] for k in ("B", "M", "g0"))
    KP, KD, KI, theta_d = 80.0, 10.0, 40.0, 0.5

    def f(t, y):
        theta, v, z = y
        e = theta_d - theta
        F = KP * e - KD * v + KI * z
        return np.array([v, (F + M * g0) / (B + M), e])

    t0 = time.perf_counter()
    solve_ivp(f, (0, DURATION), np.zeros(3), method="RK45", max_step=DT, t_eval=np.arange(0, DURATION + DT / 2, DT))
    return time.perf_counter() - t0


def threads_speedup():
    cases = [dict(set={"KP": 60 + i}) for i in range(4)]
    one = lambda: min_time(lambda: [robosim.run("mass_pulley_pid", duration=DURATION, **c) for c in cases])
    def two():
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            return min_time(lambda: list(pool.map(lambda c: robosim.run("mass_pulley_pid", duration=DURATION, **c), cases)))
    return one(), two()


def min_time(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


cpp_sim, steps = min(simulate_s() for _ in range(3))
empty_sim, _ = min(simulate_s(controller=Touch()) for _ in range(3))
pid_sim, _ = min(simulate_s(controller=ScalarPid()) for _ in range(3))
evaluations = 4 * steps
overhead_us = (empty_sim - cpp_sim) / evaluations * 1e6
pid_us = (pid_sim - cpp_sim) / evaluations * 1e6
cpp_run = best(lambda: whole_run_s())
py_run = best(lambda: whole_run_s(controller=ScalarPid()))
scipy = best(scipy_loop_s)
seq, par = min(threads_speedup() for _ in range(2))

print(f"| what (mass_pulley_pid, {DURATION:g} s at dt = {DT:g} s: {steps} RK4 steps, {evaluations} evaluations) | measured |")
print("|---|---|")
print(f"| robosim's overhead per evaluation of a Python controller (reads q, q', writes the command) | {overhead_us:.2f} us |")
print(f"| the scalar Python PID's evaluation over the C++ PID's (the call and its arithmetic) | {pid_us:.2f} us |")
print(f"| simulation: C++ PID / Python PID | {cpp_sim:.3f} s / {pid_sim:.3f} s |")
print(f"| whole run (with the reruns at dt/2, dt/4 for the checks): C++ PID / Python PID | {cpp_run:.2f} s / {py_run:.2f} s |")
print(f"| the same closed loop in NumPy + SciPy solve_ivp (RK45, max_step = dt, logged every dt) | {scipy:.2f} s |")
print(f"| SciPy loop / Python-PID simulation | {scipy / pid_sim:.1f}x |")
print(f"| 4 exercises (C++ PID, 30 s): one after the other / 2 threads | {seq:.2f} s / {par:.2f} s = {seq / par:.2f}x |")
print(f"machine: {os.cpu_count()} cores, {platform.system()} {platform.release()} {platform.machine()}, Python {platform.python_version()}, "
      f"{time.strftime('%Y-%m-%dT%H:%MZ', time.gmtime())}")
