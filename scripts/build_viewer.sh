#!/usr/bin/env bash
# Installs the viewer's locked npm packages (npm ci) and bundles viewer/dist/bundle.js (esbuild),
# each only when its inputs changed. Needs node and npm (scripts/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/../viewer"
lock_sum=$(sha256sum package-lock.json | cut -d' ' -f1)
stamp=node_modules/.placecover-lock-sha256
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$lock_sum" ]; then
  echo "setup: npm ci in viewer/" >&2
  npm ci --no-audit --no-fund --loglevel=error
  echo "$lock_sum" >"$stamp"
fi
if [ ! -f dist/bundle.js ] || [ -n "$(find src build.mjs package-lock.json -newer dist/bundle.js -print -quit)" ]; then
  node build.mjs
else
  echo "setup: viewer/dist/bundle.js is up to date" >&2
fi
