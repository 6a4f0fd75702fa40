#!/usr/bin/env bash
# The browser test's out/ folder: four real runs, small and short, one with a failed check
# (mass_pulley_pid with KP = 2 violates the Routh condition), then the report of it.
#   make_fixture.sh BUILD_DIR FIXTURE_DIR
set -euo pipefail
build="$1"
out="$2"
rm -rf "$out"
mkdir -p "$out"
small=(--quiet --render all --width 320 --height 180)
for bin in rp_task_frame_fl ft_contact planar2r_circle mass_pulley_pid report; do
  [ -x "$build/scenarios/$bin" ] || [ -x "$build/tools/$bin" ] ||
    { echo "make_fixture: $bin is not built (cmake --build $build)" >&2; exit 1; }
done
# Two at a time: the machine has two cores.
"$build/scenarios/rp_task_frame_fl" --out "$out/rp_task_frame_fl" "${small[@]}" --fps 10 &
a=$!
"$build/scenarios/ft_contact" --out "$out/ft_contact" "${small[@]}" &
b=$!
wait "$a"
wait "$b"
# Three trials in slow motion (time_scale 4): plots against the time within a trial, and an x-y plot.
"$build/scenarios/planar2r_circle" --out "$out/planar2r_circle" "${small[@]}" --fps 10 &
c=$!
# A wrong gain with --check: exit 1 (a check failed), the outputs and the summary's count of it written.
rc=0
"$build/scenarios/mass_pulley_pid" --out "$out/mass_pulley_pid" "${small[@]}" --set KP=2 --duration 4 --check || rc=$?
wait "$c"
[ "$rc" -eq 1 ] || { echo "make_fixture: mass_pulley_pid --set KP=2 --check exited $rc, not 1" >&2; exit 1; }
"$build/tools/report" "$out"
"$build/tools/report" --single "$out/mass_pulley_pid"
