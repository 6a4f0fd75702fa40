"""A PID with anti-windup, written in Python, graded by the mass-pulley exercise (seed 000 ex. 3).

The motor's force is limited to |F| <= F_max; while it saturates, the integrator stops integrating
an error that would push it further (conditional integration), so that the load does not overshoot
when the limit lets go. The exercise grades it by what the plant did: the load reaches theta_d and
the force balances gravity (its own-law checks, the PID's closed form, do not apply to this law).

    PYTHONPATH=build/python python3 examples/python/pid_anti_windup.py [FIGURE.png]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import robosim


class AntiWindupPid(robosim.Controller):
    parameters = [robosim.Param("kp", 80.0, "N/m", "proportional gain"),
                  robosim.Param("kd", 20.0, "N s/m", "derivative gain"),
                  robosim.Param("ki", 40.0, "N/(m s)", "integral gain"),
                  robosim.Param("f_max", 12.0, "N", "the motor's force limit"),
                  robosim.Param("anti_windup", 1.0, "", "1: hold the integral while saturated; 0: a plain PID")]

    def name(self):
        return "anti_windup_pid"

    def state(self):
        return [("z", "m s", "integral of the error, held while saturated")]

    def signals(self):
        return [("F_unlimited", "N", "the PID's force before the limit")]

    def configure(self, model):
        self.model = model
        self.dof = model.dof_of_joint(model.joints[0])

    def compute(self, obs, x, out):
        theta_d = self.model.joint_reference(obs.t)[0][0]
        e = theta_d - obs.q[self.dof]
        p = self.p
        f = p["kp"] * e - p["kd"] * obs.qd[self.dof] + p["ki"] * x[0]
        limited = float(np.clip(f, -p["f_max"], p["f_max"]))
        out.command[:] = 0
        out.command[self.dof] = limited
        # Integrate only while the limit does not hold the force, or the error pulls it back.
        windup_held = p["anti_windup"] and limited != f and np.sign(e) == np.sign(f)
        out.state_dot[0] = 0.0 if windup_held else e
        out.signals[0] = f


figure = sys.argv[1] if len(sys.argv) > 1 else "pid_anti_windup.png"
runs = {
    "anti-windup": robosim.run("mass_pulley_pid", duration=20.0, controller=AntiWindupPid()),
    "no anti-windup": robosim.run("mass_pulley_pid", duration=20.0, controller=AntiWindupPid(),
                                  controller_set={"anti_windup": 0}),
}
fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
for label, r in runs.items():
    top.plot(r.log["t"], r.log["theta"], label=label)
    bottom.plot(r.log["t"], r.log["u_theta"], label=label)
top.axhline(0.5, color="black", linestyle="--", linewidth=1, label="theta_d")
top.set_ylabel("theta [m]")
bottom.set_ylabel("F [N]")
bottom.set_xlabel("t [s]")
top.legend()
top.set_title("mass_pulley_pid with a Python PID, force limited to 12 N")
fig.tight_layout()
fig.savefig(figure, dpi=100)
for label, r in runs.items():
    print(f"{label}: {r.status}, overshoot {max(r.log['theta']) - 0.5:+.3f} m")
    for c in r.checks:
        verdict = "pass" if c["pass"] else "FAIL" if c["pass"] is False else "n/a "
        print(f"  {verdict}  {c['name']}" + ("" if c["pass"] is not None else f" ({c['reason']})"))
print(f"wrote {figure}")
