#!/usr/bin/env bash
# Installs the Debian packages robosim builds against. Idempotent; runs as root
# without prompts (uses sudo when not root).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libeigen3-dev liburdfdom-dev libosmesa6-dev
  libpng-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libgtest-dev
  libplplot-dev plplot-driver-cairo
  ffmpeg
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
