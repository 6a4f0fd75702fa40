#!/usr/bin/env bash
# The sweep's speed against the ways a user would otherwise make many runs (docs/user/sweeps.md):
# N runs of rp_task_frame_fl over a kp_t grid, --render none, each way timed on this machine.
#   bash bench/bench_sweep.sh [N] [BUILD_DIR]     (default 1000 runs, build/)
# Prints a Markdown table: runs/s of `sweep --jobs 1`, `sweep --jobs 2`, `mpirun -n 2 sweep --jobs 1`,
# a shell loop over the scenario binary, and GNU parallel over it (-j 2).
set -euo pipefail
n="${1:-1000}"
build="${2:-build}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
sweep="$build/tools/sweep"
binary="$build/scenarios/rp_task_frame_fl"
grid="kp_t=1:9:$n"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

seconds() {  # the wall time of a command, in seconds
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>&1
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}

# The values of the grid, as the sweep makes them (from 1 to 9 in n values).
values=$(awk -v n="$n" 'BEGIN { for (i = 0; i < n; ++i) printf "%.17g\n", (n == 1 ? 1 : 1 + 8 * i / (n - 1)) }')
loop() {
  local i=0
  for v in $values; do
    "$binary" --set kp_t="$v" --render none --quiet --out "$work/loop/$i"
    i=$((i + 1))
  done
}

t_j1=$(seconds "$sweep" rp_task_frame_fl --grid "$grid" --jobs 1 --quiet --out "$work/j1")
t_j2=$(seconds "$sweep" rp_task_frame_fl --grid "$grid" --jobs 2 --quiet --out "$work/j2")
t_mpi=$(seconds mpirun -n 2 --oversubscribe "$sweep" rp_task_frame_fl --grid "$grid" --jobs 1 --quiet --out "$work/mpi")
t_loop=$(seconds loop)
export binary work
t_par=$(seconds parallel -j 2 '"$binary" --set kp_t={} --render none --quiet --out "$work/par/{#}"' ::: $values)

rate() { echo "scale=1; $n / $1" | bc -l; }
ratio() { echo "scale=2; $1 / $2" | bc -l; }
echo "| way ($n runs of rp_task_frame_fl, --render none) | wall [s] | runs/s | vs sweep --jobs 1 |"
echo "|---|---|---|---|"
printf "| \`sweep --jobs 1\` | %.1f | %s | 1 |\n" "$t_j1" "$(rate "$t_j1")"
printf "| \`sweep --jobs 2\` | %.1f | %s | %s |\n" "$t_j2" "$(rate "$t_j2")" "$(ratio "$t_j1" "$t_j2")"
printf "| \`mpirun -n 2 sweep --jobs 1\` | %.1f | %s | %s |\n" "$t_mpi" "$(rate "$t_mpi")" "$(ratio "$t_j1" "$t_mpi")"
printf "| shell loop over the binary | %.1f | %s | %s |\n" "$t_loop" "$(rate "$t_loop")" "$(ratio "$t_j1" "$t_loop")"
printf "| GNU parallel -j 2 over the binary | %.1f | %s | %s |\n" "$t_par" "$(rate "$t_par")" "$(ratio "$t_j1" "$t_par")"
echo "machine: $(nproc) cores, $(uname -srm), $(date -u +%Y-%m-%dT%H:%MZ)"
