"""The RP robot's task-frame errors (seed 000 ex. 2) against their closed form.

Runs rp_task_frame_fl, takes the tangential and normal errors the plant made (err_t, err_n: the
end effector against the path, in the path's frame) and the closed-form solution of
e'' + kd e' + kp e = 0 the scenario logs beside them (e_t_cf, e_n_cf), and draws both.

    PYTHONPATH=build/python python3 examples/python/rp_task_frame_errors.py [FIGURE.png]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import robosim

figure = sys.argv[1] if len(sys.argv) > 1 else "rp_task_frame_errors.png"
r = robosim.run("rp_task_frame_fl", set={"kp_t": 9, "kd_t": 3})  # zeta = 0.5 along the path
log = r.log
t = log["t"]
fig, ax = plt.subplots(figsize=(8, 4.5))
for name, cf, colour in (("err_t", "e_t_cf", "tab:blue"), ("err_n", "e_n_cf", "tab:red")):
    ax.plot(t, log[name], color=colour, label=f"{name} (plant) [{r.units[name]}]")
    ax.plot(t, log[cf], ":", color="black", linewidth=1.5, label=f"{cf} (closed form)")
ax.set_xlabel("t [s]")
ax.set_ylabel("task-frame error [m]")
ax.set_title("rp_task_frame_fl: errors along (t) and across (n) the path")
ax.legend()
ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(figure, dpi=100)
deviation = max(np.max(np.abs(log["err_t"] - log["e_t_cf"])), np.max(np.abs(log["err_n"] - log["e_n_cf"])))
print(f"{r.status}: largest deviation from the closed form {deviation:.2e} m over {len(t)} rows; wrote {figure}")
for c in r.checks:
    print(f"  {'pass' if c['pass'] else 'FAIL' if c['pass'] is False else 'skip'}  {c['name']}")
