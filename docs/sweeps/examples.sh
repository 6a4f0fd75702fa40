#!/usr/bin/env bash
# The sweep examples of docs/user/sweeps.md, reproduced: each writes its folder
# under out/sweeps/, and the figures docs/user/sweeps.md shows are copies of its plots/ files (docs/sweeps/).
#   bash docs/sweeps/examples.sh [BUILD_DIR]
set -euo pipefail
build="${1:-build}"
sweep="$build/tools/sweep"

# 1. Settling time and overshoot of rp_task_frame_fl's tangential error over (kp_t, kd_t): measured
#    from each run's log (--metric), with the critical damping zeta = kd_t / (2 sqrt(kp_t)) = 1 drawn
#    over the heatmaps; then the measured overshoot against exp(-pi zeta / sqrt(1 - zeta^2)).
"$sweep" rp_task_frame_fl --grid kp_t=2:20:10 --grid kd_t=1:10:10 --duration 30 \
  --metric 'settling_time=settling_time(err_t,0.02)' --metric 'overshoot=overshoot(err_t)' \
  --plot settling_time --plot overshoot --boundary 'zeta[0]=1' --fresh --out out/sweeps/rp_gains
python3 - out/sweeps/rp_gains/sweep.csv <<'PY'
import csv, math, sys
worst = 0.0
rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    z = float(r["zeta[0]"])
    textbook = math.exp(-math.pi * z / math.sqrt(1 - z * z)) if z < 1 else 0.0
    worst = max(worst, abs(float(r["overshoot"]) - textbook))
best = min(rows, key=lambda r: float(r["settling_time"]))
print(f"rp_gains: {len(rows)} runs; measured overshoot vs exp(-pi zeta/sqrt(1-zeta^2)): max difference {worst:.1e}; "
      f"fastest 2% settling {float(best['settling_time']):.3f} s at kp_t={float(best['kp_t']):g}, kd_t={float(best['kd_t']):g} "
      f"(zeta {float(best['zeta[0]']):.3f})")
PY

# 2. The Routh boundary of mass_pulley_pid: the simulation's own stability verdict (the envelope of its
#    error) over (KI, KP) at KD = 20, with the closed-form boundary KP = (B + M) KI / KD drawn over it
#    (routh_margin = KP - (B + M) KI / KD = 0).
"$sweep" mass_pulley_pid --grid KI=5:100:16 --grid KP=1:20:16 --plot stable --boundary routh_margin \
  --fresh --out out/sweeps/routh_boundary

# 3. The final estimation error of polar2r_adaptive over 200 random payload masses: the worst of the
#    four coefficients' relative errors |rho_hat_i / rho_i - 1| after 30 s, against m_p.
"$sweep" polar2r_adaptive --random 'm_p=uniform(0.5,5)' --samples 200 --seed 1 --plot estimate_error_final \
  --fresh --out out/sweeps/payloads

# 4. Exam variants of planar2r_circle: 30 random circles, speeds and offset starts (drawn to 2 decimals,
#    as the sheet prints them), with the answers each run verified; failed variants left out and listed.
"$sweep" planar2r_circle --random 'C0[0]=uniform(0,0.7)' --random 'C0[1]=uniform(0,0.7)' --random 'R=uniform(0.05,0.25)' \
  --random 'v=uniform(1,4)' --random 'q0[1]=uniform(0.3,1.2)' --samples 30 --seed 2026 --decimals 2 \
  --answers variants.md --fresh --out out/sweeps/variants

# The figures and the sheet docs/user/sweeps.md shows.
cp out/sweeps/rp_gains/plots/settling_time.png docs/sweeps/rp_settling_time.png
cp out/sweeps/rp_gains/plots/overshoot.png docs/sweeps/rp_overshoot.png
cp out/sweeps/routh_boundary/plots/stable.png docs/sweeps/routh_boundary.png
cp out/sweeps/payloads/plots/estimate_error_final.png docs/sweeps/payload_estimate_error.png
cp out/sweeps/variants/variants.md docs/sweeps/planar2r_circle_variants.md
