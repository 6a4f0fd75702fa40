#!/usr/bin/env bash
# The sweep examples of the README ("Sweeps and Monte Carlo"), reproduced: each writes its folder
# under out/sweeps/ and the figure the README shows is its plots/ file.
#   bash docs/sweeps/examples.sh [BUILD_DIR]
set -euo pipefail
build="${1:-build}"
# The Routh boundary of mass_pulley_pid: the simulation's own stability verdict (the envelope of its
# error) over (KI, KP) at KD = 20, with the closed-form boundary KP = (B + M) KI / KD drawn over it
# (routh_margin = KP - (B + M) KI / KD = 0). docs/sweeps/routh_boundary.png is its plots/stable.png.
"$build/tools/sweep" mass_pulley_pid --grid KI=5:100:16 --grid KP=1:20:16 --plot stable --boundary routh_margin \
  --fresh --out out/sweeps/routh_boundary
