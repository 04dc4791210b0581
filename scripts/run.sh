#!/usr/bin/env bash
# Set up, build and run the main job on the bundled default scenario (the README's first command).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
"${BUILD_DIR:-build}/placecover" robot check robots/manlift/robot.yaml
"${BUILD_DIR:-build}/placecover" plan scenarios/manlift_facade/scenario.yaml --out out/manlift_facade
"${BUILD_DIR:-build}/placecover" report out/manlift_facade/solution.json
