"""Slotine-Li estimates of the polar 2R's payload (seed 003) for three payloads on one figure.

Runs polar2r_adaptive with payload masses 1, 2 and 4 kg and draws the estimates rho_hat(t) of the
four coefficients the adaptive law learns, with their true values (summary values rho_true) dashed.

    PYTHONPATH=build/python python3 examples/python/adaptive_payloads.py [FIGURE.png]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import robosim

figure = sys.argv[1] if len(sys.argv) > 1 else "adaptive_payloads.png"
fig, axes = plt.subplots(2, 2, sharex=True, figsize=(9, 6))
for mass, colour in ((1.0, "tab:blue"), (2.0, "tab:orange"), (4.0, "tab:green")):
    r = robosim.run("polar2r_adaptive", set={"m_p": mass})
    print(f"m_p = {mass} kg: {r.status}, worst relative error {r.values['estimate_error_final']:.1e}")
    for i, ax in enumerate(axes.flat):
        name = f"rho{i + 1}_hat"
        ax.plot(r.log["t"], r.log[name], color=colour, label=f"m_p = {mass:g} kg")
        ax.axhline(r.values["rho_true"][i], color=colour, linestyle="--", linewidth=1)
        ax.set_title(name + (f" [{r.units[name]}]" if r.units.get(name) else ""))
for ax in axes[1]:
    ax.set_xlabel("t [s]")
axes[0][0].legend()
fig.suptitle("polar2r_adaptive: estimates (solid) and true values (dashed)")
fig.tight_layout()
fig.savefig(figure, dpi=100)
print(f"wrote {figure}")
