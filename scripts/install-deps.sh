#!/usr/bin/env bash
# Installs the Debian packages robosim builds against, the report's npm package (report/web: uPlot)
# and the browser test's (tests/report/browser), exactly as their package-lock.json files pin them.
# Idempotent; runs as root without prompts (uses sudo when not root).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential clang cmake pkg-config
  libmujoco-dev libeigen3-dev liburdfdom-dev libosmesa6-dev
  libpng-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libgtest-dev libssl-dev
  libplplot-dev plplot-driver-cairo
  libopenmpi-dev openmpi-bin
  parallel bc
  ffmpeg
  libkainjow-mustache-dev chromium
  python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib python3-scipy
  strace
  locales
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# node and npm run the browser test; a node from elsewhere (NodeSource bundles npm) is fine too.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The report's interactive plots: uPlot, inlined into the pages at build time (report/CMakeLists.txt).
report_web=report/web
if [ ! -f "$report_web/node_modules/.package-lock.json" ] ||
   [ "$report_web/package-lock.json" -nt "$report_web/node_modules/.package-lock.json" ]; then
  echo "install-deps: npm ci in $report_web"
  # Without it the build still works and the pages show the plots as PNGs only: said, not fatal.
  (cd "$report_web" && npm ci --no-audit --no-fund --loglevel=error) ||
    echo "install-deps: npm ci failed in $report_web; the report pages get no interactive plots until it succeeds (then run cmake again)" >&2
fi

# puppeteer-core drives the system's /usr/bin/chromium: it must never download a browser.
browser_test=tests/report/browser
if [ ! -f "$browser_test/node_modules/.package-lock.json" ] ||
   [ "$browser_test/package-lock.json" -nt "$browser_test/node_modules/.package-lock.json" ]; then
  echo "install-deps: npm ci in $browser_test"
  # Only the browser test needs it: a failure (no registry reachable) is said, not fatal.
  (cd "$browser_test" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error) ||
    echo "install-deps: npm ci failed in $browser_test; the browser test (ctest -L browser) fails until it succeeds" >&2
fi
