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
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"

if [ "$mode" = test ]; then
  ctest --test-dir build --output-on-failure -j "$(nproc)"
  exit $?
fi

status=0
while read -r name; do
  [ -n "$name" ] || continue
  echo "== $name"
  if ! "build/scenarios/$name" --out "out/$name" --render all --check; then
    echo "!! $name: failed (see out/$name/summary.json)" >&2
    status=1
  fi
done < build/scenarios/scenarios.txt
# The page of every run, from their summary.json files: out/index.html.
if ! build/tools/report out; then
  echo "!! report: out/index.html not written" >&2
  status=1
fi
exit $status
