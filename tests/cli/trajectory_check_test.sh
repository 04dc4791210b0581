#!/usr/bin/env bash
# Issue 23's independent check of the exported trajectories, on a small copy of every bundled
# scenario in both modes: `placecover export --format csv --dt 0.001`, then trajectory_check
# (bench/planner/trajectory_check.cpp: its own differences of the exported positions, its own
# path geometry, the state validator at each partial's base pose) must find no violation. The
# fetch_table copies also start with the wrist roll near pi (a copy of robots/fetch/robot.yaml
# with another transport), so that mode best's trajectories cross a continuous joint's +-pi.
# Scenarios whose robot lives in the shared models folder are left out without it.
# `bench/modes.sh --check` runs the same check on the full scenarios (docs/benchmarks.md).
# Usage: trajectory_check_test.sh PLACECOVER_BINARY SOURCE_DIR TRAJECTORY_CHECK_BINARY
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
checker=$3

crossings=0
for scenario in $(bundled); do
  small "$scenario"
  if [ "$scenario" = fetch_table ]; then
    # The wrist roll's transport angle at 3.0 rad: edges to the guards go the short way across pi.
    sed -e "s#^urdf: .*#urdf: $models/fetch/fetch.urdf#" -e "s#^srdf: .*#srdf: $models/fetch/fetch.srdf#" \
      -e "s#^joint_limits: #joint_limits: $src/robots/fetch/#" \
      -e 's#wrist_roll_joint: 0.0}#wrist_roll_joint: 3.0}#' "$src/robots/fetch/robot.yaml" >"$tmp/fetch.yaml"
    sed -i "s#^robot: .*#robot: $tmp/fetch.yaml#" "$tmp/$scenario.yaml"
  fi
  for mode in paper best; do
    out="$tmp/$scenario-$mode"
    if ! "$bin" plan "$tmp/$scenario.yaml" --mode "$mode" --out "$out" >"$tmp/plan.log" 2>&1; then
      fail "plan $scenario $mode (small copy): $(tail -3 "$tmp/plan.log")"
      continue
    fi
    if ! "$bin" export "$out/solution.json" --format csv --dt 0.001 --out "$out/t.csv" \
      2>"$tmp/err"; then
      fail "export $scenario $mode: $(cat "$tmp/err")"
      continue
    fi
    if "$checker" "$tmp/$scenario.yaml" "$out/solution.json" "$out/t.csv" >"$tmp/row" \
      2>"$tmp/err"; then
      pass
    else
      fail "check $scenario $mode: $(cat "$tmp/row" "$tmp/err")"
    fi
    cat "$tmp/row"
    # Field 13 of the row: samples at which a continuous joint crosses an odd multiple of pi.
    crossings=$((crossings + $(awk -F'|' '{gsub(/ /, "", $13); print $13 + 0}' "$tmp/row")))
  done
done
# With the Fetch model, mode best's fetch_table copy wraps across +-pi.
if [ -f "$models/fetch/fetch.urdf" ]; then
  if [ "$crossings" -gt 0 ]; then pass; else fail "no trajectory crossed a continuous joint's pi"; fi
fi
finish
