#!/usr/bin/env bash
# robots/tiago and scenarios/tiago_hood load and plan: `robot check` is clean (transport free of
# self-collision, stable), and a small copy of the scenario (its robot, hood mesh, stand and
# settings; few points, one pose beside each edge, a coarse map) plans in both modes and covers
# at least half of its points.
# Needs the TIAGo model in the shared models folder beside the project (or PLACECOVER_MODELS_DIR);
# without it the test is skipped (exit 77).
# Usage: tiago_hood_test.sh PLACECOVER_BINARY SOURCE_DIR
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"

models=${PLACECOVER_MODELS_DIR:-$src/../shared/models}
if [ ! -f "$models/tiago/tiago_no_hand.urdf" ]; then
  echo "SKIPPED: TIAGo model missing in $models (set PLACECOVER_MODELS_DIR)"
  exit 77
fi
# The robot config names the model relative to the checkout; point it at $models instead.
sed "s#^urdf: .*#urdf: $models/tiago/tiago_no_hand.urdf#" "$src/robots/tiago/robot.yaml" \
  >"$tmp/robot.yaml"

if "$bin" robot check "$tmp/robot.yaml" >"$tmp/check" 2>&1 &&
  grep -q "self-collision at transport: free" "$tmp/check" &&
  grep -q "): stable" "$tmp/check" && ! grep -q warning "$tmp/check"; then
  pass
else
  fail "robot check robots/tiago/robot.yaml: $(cat "$tmp/check")"
fi

# The scenario with 12 points, one pose facing each edge of the hood, a coarse map.
poses='[[0, -0.8, 1.5707963], [0, 0.8, -1.5707963], [-1, 0, 0], [1, 0, 3.14159265]]'
sed -e "s#^robot: .*#robot: $tmp/robot.yaml#" \
  -e "s#mesh: hood.stl#mesh: $src/scenarios/tiago_hood/hood.stl#" \
  -e "s#^  target_points: .*#  target_points: 12#" \
  -e "s#^  resolution: .*#  resolution: 0.15#" -e "s#^  samples: .*#  samples: 20000#" \
  -e "/^  grid:/,/^task:/c\\  poses: $poses\\ntask:" \
  "$src/scenarios/tiago_hood/scenario.yaml" >"$tmp/hood.yaml"
# Mode paper as the scenario says; mode best at 0 cm clearance (its 1 cm default costs a distance
# query per state on these meshes: 30 s here instead of 2 s, issue 21).
sed 's/^task:/task:\n  clearance: 0/' "$tmp/hood.yaml" >"$tmp/hood0.yaml"
for run in "paper hood" "best hood0"; do
  read -r mode file <<<"$run"
  if "$bin" plan "$tmp/$file.yaml" --mode "$mode" --out "$tmp/$mode" >"$tmp/plan.log" 2>&1 &&
    python3 -c 'import json, sys; m = json.load(open(sys.argv[1]))["metrics"]
sys.exit(0 if m["target_points"] == 12 and m["coverage"] >= 0.5 else 1)' \
      "$tmp/$mode/solution.json"; then
    pass
  else
    fail "plan tiago_hood (small copy) --mode $mode: $(tail -5 "$tmp/plan.log")"
  fi
done
finish
