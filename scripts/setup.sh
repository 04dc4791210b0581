#!/usr/bin/env bash
# Installs every Debian 12 package placecover needs to build, test and benchmark. Idempotent.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev liburdfdom-dev libfcl-dev libccd-dev libompl-dev libboost-graph-dev
  libassimp-dev libtbb-dev nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  libnanoflann-dev libzstd-dev libtinyxml2-dev libtinyxml-dev libpugixml-dev libqhull-dev libpng-dev coinor-libcbc-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  liborocos-kdl-dev libkdl-parser-dev liburdfdom-tools
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  clang-14 libclang-rt-14-dev
  chromium
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#PACKAGES[@]} packages present" >&2
fi

# The HTML report's front end (viewer/): Node.js and npm come with the machine (installed from
# Debian's packages only when missing); npm ci installs the locked packages; esbuild bundles them
# into viewer/dist/bundle.js, which `placecover report` inlines. Each step is skipped when its
# output is up to date.
cd "$(dirname "$0")/.."
node_missing=()
command -v node >/dev/null 2>&1 || node_missing+=(nodejs)
command -v npm >/dev/null 2>&1 || node_missing+=(npm)
if [ ${#node_missing[@]} -gt 0 ]; then
  echo "setup: installing ${node_missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${node_missing[@]}"
fi
scripts/build_viewer.sh
