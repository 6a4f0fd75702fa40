#!/usr/bin/env bash
# The two entry points of the README.
#   scripts/robosim.sh run   install deps, build, run every scenario with renders into out/,
#                            then write out/index.html (build/tools/report)
#   scripts/robosim.sh test  install deps, build, run the test suite (ctest)
set -euo pipefail
cd "$(dirname "$0")/.."

mode="${1:-}"
case "$mode" in
  run|test) ;;
  *) echo "usage: scripts/robosim.sh run|test" >&2; exit 2 ;;
esac

bash scripts/install-deps.sh
# clang++ compiles robosim's Eigen-heavy code in about two thirds of g++'s CPU time (docs/performance.md);
# g++ builds it as well. A CXX of the caller's, or a build folder configured
# before, keeps its compiler.
compiler=()
if [ -z "${CXX:-}" ] && [ ! -f build/CMakeCache.txt ] && command -v clang++ >/dev/null 2>&1; then
  compiler=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${compiler[@]}" >/dev/null
cmake --build build -j "$(nproc)"

if [ "$mode" = test ]; then
  ctest --test-dir build --output-on-failure -j "$(nproc)"
  exit $?
fi

# The scenarios run side by side, one per core (ROBOSIM_JOBS overrides): each is single-threaded while
# it simulates, so two overlap one's simulation with the other's rendering. Each one's console output is
# printed whole when it ends.
run_scenario() {
  local name="$1" log
  log="$(mktemp)"
  if "build/scenarios/$name" --out "out/$name" --render all --check >"$log" 2>&1; then
    { echo "== $name"; cat "$log"; }
    rm -f "$log"
  else
    { echo "== $name"; cat "$log"; echo "!! $name: failed (see out/$name/summary.json)"; } >&2
    rm -f "$log"
    return 1
  fi
}
export -f run_scenario

start=$SECONDS
status=0
jobs="${ROBOSIM_JOBS:-$(nproc)}"
grep -v '^$' build/scenarios/scenarios.txt | xargs -P "$jobs" -I{} bash -c 'run_scenario "$1"' _ {} || status=1
# The elapsed time of the runs, for the page (each run's own times are in its summary.json).
printf '{"elapsed_s": %d, "jobs": %d}\n' "$((SECONDS - start))" "$jobs" > out/run_timing.json
# The page of every run, from their summary.json files: out/index.html.
if ! build/tools/report out; then
  echo "!! report: out/index.html not written" >&2
  status=1
fi
echo "ran $(grep -c . build/scenarios/scenarios.txt) scenarios and wrote out/index.html in $((SECONDS - start)) s"
exit $status
