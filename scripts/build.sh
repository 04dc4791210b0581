#!/usr/bin/env bash
# Configures and builds placecover (Release, warnings as errors) into ${BUILD_DIR:-build}.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPLACECOVER_WERROR=ON "${launcher[@]}" >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
# The report viewer's bundle (skipped when up to date; scripts/setup.sh installs node and npm).
if command -v npm >/dev/null 2>&1; then scripts/build_viewer.sh; fi
