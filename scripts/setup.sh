#!/usr/bin/env bash
# Installs every Debian 12 package placecover needs to build, test and benchmark. Idempotent.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev liburdfdom-dev libfcl-dev libccd-dev libompl-dev libboost-graph-dev
  libassimp-dev libtbb-dev nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev
  libnanoflann-dev libzstd-dev libtinyxml2-dev libpng-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  liborocos-kdl-dev libkdl-parser-dev liburdfdom-tools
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
