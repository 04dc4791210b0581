#!/usr/bin/env bash
# `placecover export` (docs/export.md): the joint_trajectory export (YAML and JSON) of a small copy
# of every bundled scenario passes a re-implementation of ros2_control's
# joint_trajectory_controller acceptance rules (jtc_check.py), the CSV has one row per sample,
# and bad input is a one-line error with exit 2 that writes nothing.
# Scenarios whose robot lives in the shared models folder are left out without it.
# Also: `plan` with a robot without acceleration limits stops at once (exit 2) naming the joint.
# Each plan's mission: its base legs are in the export (placecover-base-leg documents, checked
# by jtc_check.py) and pass the independent leg check (leg_check.cpp).
# Usage: export_test.sh PLACECOVER_BINARY SOURCE_DIR [LEG_CHECK_BINARY]
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
here=$(dirname "${BASH_SOURCE[0]}")
leg_check=${3:-}  # the leg_check binary (optional third argument)

# expect CODE TEXT -- CMD...: CMD exits CODE and its stderr (one line) contains TEXT.
expect() {
  local code=$1 text=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -eq "$code" ] && grep -qF -- "$text" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -le 1 ]; then
    pass
  else
    fail "$* exited $rc (expected $code with '$text'): $(cat "$tmp/err")"
  fi
}

# check WHAT -- CMD...: CMD succeeds.
check() {
  local what=$1
  shift 2
  if "$@"; then pass; else fail "$what"; fi
}

# Bad input that needs no timed solution: exit 2, one line naming the file or option.
expect 2 "$tmp/none.json: cannot open file" -- "$bin" export "$tmp/none.json" --format csv
printf '{"format": "placecover-solution", ' >"$tmp/bad.json"
expect 2 "$tmp/bad.json: malformed JSON" -- "$bin" export "$tmp/bad.json" --format csv
for dt in 0 nan 100 -1; do
  expect 2 "--dt: expected a sampling step in [0.0001, 10] (s; docs/limits.md), got '$dt'" -- \
    "$bin" export "$tmp/bad.json" --format csv --dt "$dt"
done
expect 2 "cannot tell the encoding from '$tmp/x.txt'" -- \
  "$bin" export "$tmp/bad.json" --format joint_trajectory --out "$tmp/x.txt"
expect 2 "--format" -- "$bin" export "$tmp/bad.json" --format rosbag
# A robot without acceleration limits: plan stops at once, naming the robot file and the joint.
sed -e '/^joint_limits:/,$d' -e "s#^urdf: .*#urdf: $src/robots/humanoid/humanoid.urdf#" \
  "$src/robots/humanoid/robot.yaml" >"$tmp/nolimits.yaml"
sed "s#^robot: .*#robot: $tmp/nolimits.yaml#" "$src/scenarios/small_humanoid/scenario.yaml" \
  >"$tmp/nolimits_scenario.yaml"
expect 2 "$tmp/nolimits.yaml: planning joint 'hip_yaw' has no acceleration limit" -- \
  "$bin" plan "$tmp/nolimits_scenario.yaml" --out "$tmp/nolimits_out"
check "a plan that fails on limits writes nothing" -- test ! -e "$tmp/nolimits_out/solution.json"

for scenario in $(bundled); do
  small "$scenario"
  out="$tmp/plan_$scenario"
  if ! "$bin" plan "$tmp/$scenario.yaml" --out "$out" >"$tmp/plan.log" 2>&1; then
    fail "plan $scenario (small copy): $(tail -3 "$tmp/plan.log")"
    continue
  fi
  if ! grep -q '"timing"' "$out/solution.json"; then
    [ "$failed" -eq 0 ] || finish
    echo "SKIPPED: plan writes no trajectory.timing yet ($passed checks passed)"
    exit 77
  fi
  for enc in yaml json; do
    if "$bin" export "$out/solution.json" --format joint_trajectory --out "$out/jt.$enc" \
      >/dev/null 2>"$tmp/err" &&
      python3 "$here/jtc_check.py" "$out/jt.$enc" "$out/solution.json" >"$tmp/check"; then
      pass
    else
      fail "export $scenario ($enc): $(cat "$tmp/err" "$tmp/check")"
    fi
  done
  # The independent check of the mission's legs (leg_check.cpp): the real robot at transport
  # along every stored path against the environment, the motion model's limits.
  if [ -n "$leg_check" ]; then
    if "$leg_check" "$tmp/$scenario.yaml" "$out/solution.json" >"$tmp/legs" 2>&1; then
      pass
      echo "$scenario: $(tail -1 "$tmp/legs")"
    else
      fail "leg check $scenario: $(head -5 "$tmp/legs")"
    fi
  fi
  # A mode best plan of a robot with a base model has a mission: its legs are exported too.
  if python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); m = d.get("mission")
n = len(d["partial_solutions"]); legs = [l for l in m["legs"] if l["time_s"] is not None] if m else []
docs = json.load(open(sys.argv[2]))
assert m and (n < 2 or legs), "no mission legs"
assert sum(x["format"] == "placecover-base-leg" for x in docs) == len(legs)' \
    "$out/solution.json" "$out/jt.json"; then
    pass
  else
    fail "export $scenario: the mission's legs are not all in the export"
  fi
  # stdout is YAML, the same as --out x.yaml
  "$bin" export "$out/solution.json" --format joint_trajectory >"$out/stdout.yaml" 2>/dev/null
  check "export $scenario to stdout = the .yaml file" -- cmp -s "$out/stdout.yaml" "$out/jt.yaml"
  # CSV: a header and one row per sample of the JSON export, times per partial increasing.
  "$bin" export "$out/solution.json" --format csv --dt 0.05 --out "$out/t.csv" 2>/dev/null
  "$bin" export "$out/solution.json" --format joint_trajectory --dt 0.05 --out "$out/t.json" \
    2>/dev/null
  if python3 - "$out/t.csv" "$out/t.json" <<'PY'; then
import csv, json, sys
rows = list(csv.reader(open(sys.argv[1])))
docs = json.load(open(sys.argv[2]))
arm = [d for d in docs if d["format"] == "placecover-trajectory"]
n = len(arm[0]["joint_trajectory"]["joint_names"]) if arm else 0
base = rows[0][-4:] == ["leg", "base_x", "base_y", "base_yaw"]  # a mission: its legs too

assert rows[0][:2] == ["partial", "t"] and len(rows[0]) == 2 + 3 * n + 4 * base, rows[0]
def points(d):
    key = "joint_trajectory" if d["format"] == "placecover-trajectory" else "multi_dof_joint_trajectory"
    return d[key]["points"]
assert len(rows) - 1 == sum(len(points(d)) for d in docs)
i = 1
for d in docs:
    for p in points(d):
        r = rows[i]; i += 1
        t = p["time_from_start"]["sec"] + p["time_from_start"]["nanosec"] * 1e-9
        assert abs(float(r[1]) - t) < 1e-9
        if d["format"] == "placecover-trajectory":
            assert int(r[0]) == d["partial_index"]
            assert [float(x) for x in r[2:2 + n]] == p["positions"]
        else:
            assert r[0] == "" and int(r[2 + 3 * n]) == d["leg_index"], r
            assert float(r[3 + 3 * n]) == p["transforms"][0]["translation"]["x"], r
PY
    pass
  else
    fail "export $scenario: CSV rows do not match the JSON samples"
  fi
done

# Bad timed input: exit 2, one line naming the file and the key, nothing written.
sol=$tmp/plan_small_humanoid/solution.json
python3 -c 'import json, sys; d = json.load(open(sys.argv[1]))
del d["partial_solutions"][0]["trajectory"]["timing"]; json.dump(d, open(sys.argv[2], "w"))' \
  "$sol" "$tmp/untimed.json"
expect 2 "$tmp/untimed.json: key 'partial_solutions[0].trajectory': has no 'timing'" -- \
  "$bin" export "$tmp/untimed.json" --format joint_trajectory --out "$tmp/u.yaml"
check "a failed export writes no file" -- test ! -e "$tmp/u.yaml"
python3 -c 'import json, sys; d = json.load(open(sys.argv[1]))
d["partial_solutions"][0]["trajectory"]["timing"]["duration_s"] += 1; json.dump(d, open(sys.argv[2], "w"))' \
  "$sol" "$tmp/edited.json"
expect 2 "$tmp/edited.json: key 'partial_solutions[0].trajectory.timing': the trajectory rebuilt" -- \
  "$bin" export "$tmp/edited.json" --format csv
finish
