#!/usr/bin/env bash
# Command-line contract: exit codes, one-line errors naming the file, no output on failure.
# Usage: cli_test.sh PLACECOVER_BINARY SOURCE_DIR
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"

# expect CODE PATTERN -- command...: exit code and a one-line stderr matching PATTERN.
expect() {
  local code=$1 pattern=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  local lines
  lines=$(grep -c . "$tmp/err")
  if [ "$rc" -eq "$code" ] && { [ -z "$pattern" ] || grep -q -- "$pattern" "$tmp/err"; } &&
    [ "$lines" -le 1 ]; then
    pass
  else
    fail "$* -> rc $rc (want $code), stderr: $(cat "$tmp/err")"
  fi
}

# no_output_left DIR...: none of the output folders exists after the failed commands.
no_output_left() {
  local d
  for d in "$@"; do
    if [ -e "$tmp/$d" ]; then
      fail "output $d left behind after an error"
    else
      pass
    fi
  done
}

expect 2 "cannot open file" -- "$bin" robot check "$tmp/missing.yaml"
printf '\n' >"$tmp/empty.yaml"
expect 2 "$tmp/empty.yaml: file is empty" -- "$bin" robot check "$tmp/empty.yaml"
expect 2 "run with --help" -- "$bin" frobnicate
expect 0 "" -- "$bin" robot check "$src/robots/humanoid/robot.yaml"

# Bad scenarios: exit 2, one line naming the file, no output folder left behind.
cat >"$tmp/unknown.yaml" <<YAML
robot: $src/robots/humanoid/robot.yaml
targets: [{rectangle: {size: [1, 1]}}]
placements: {poses: [[0, -0.75, 0]]}
colour: red
YAML
expect 2 "$tmp/unknown.yaml: unknown key 'colour'" -- "$bin" plan "$tmp/unknown.yaml" --out "$tmp/o1"
sed 's/targets: .*/targets: []/; /colour/d' "$tmp/unknown.yaml" >"$tmp/notarget.yaml"
expect 2 "needs at least one target surface" -- "$bin" plan "$tmp/notarget.yaml" --out "$tmp/o2"
cat >"$tmp/noplace.yaml" <<YAML
robot: $src/robots/humanoid/robot.yaml
environment: [{name: wall, box: {size: [4, 0.1, 4]}}]
targets: [{rectangle: {size: [1, 1]}, xyz: [0, 0, 2.1]}]
placements: {poses: [[0, 0, 0]]}
YAML
expect 2 "none of the 1 placements is valid" -- "$bin" plan "$tmp/noplace.yaml" --out "$tmp/o3"
expect 2 "cannot open file" -- "$bin" plan "$tmp/nope.yaml" --out "$tmp/o4"
no_output_left o1 o2 o3 o4

# A good plan writes solution.json and nothing else (no temp files).
"$bin" plan "$src/scenarios/small_humanoid/scenario.yaml" --out "$tmp/good" >/dev/null 2>&1
if [ -f "$tmp/good/solution.json" ] && [ "$(ls "$tmp/good" | wc -l)" -eq 1 ]; then
  pass
else
  fail "plan on small_humanoid did not write exactly solution.json"
fi

# Strategy names and the bound command.
sed 's/colour: red/algorithm: {selector: fastest}/' "$tmp/unknown.yaml" >"$tmp/badsel.yaml"
expect 2 "$tmp/badsel.yaml: key 'algorithm.selector': unknown name 'fastest'" -- \
  "$bin" plan "$tmp/badsel.yaml" --out "$tmp/o5"
expect 2 "run with --help" -- "$bin" plan "$src/scenarios/small_humanoid/scenario.yaml" \
  --mode fast --out "$tmp/o6"
expect 2 "coverage: expected a fraction in (0, 1] (docs/limits.md), got '1.5'" -- \
  "$bin" bound "$src/scenarios/small_humanoid/scenario.yaml" --coverage 1.5 --out "$tmp/o7"
expect 2 "time-limit: expected a time limit in (0, 1e+06] (s; docs/limits.md), got '0'" -- \
  "$bin" bound "$src/scenarios/small_humanoid/scenario.yaml" --time-limit 0 --out "$tmp/o8"
no_output_left o5 o6 o7 o8
"$bin" bound "$src/scenarios/small_humanoid/scenario.yaml" --coverage 0.5 --out "$tmp/b" \
  >"$tmp/bound.out" 2>/dev/null
if python3 - "$tmp/b/bound.json" "$tmp/good/solution.json" <<'PY'; then
import json, sys
b = json.load(open(sys.argv[1]))
s = json.load(open(sys.argv[2]))
for key in ("optimum_placements", "lower_bound", "coverage", "coverable_points", "pairs_checked",
            "runtime_s"):
    assert key in b, key
assert b["status"] == "optimal" and b["lower_bound"] == b["optimum_placements"] >= 1
assert b["partial"]["best_placements"] <= b["optimum_placements"]
# The plan of mode best needs no fewer placements than the optimum of the same relation.
assert len(s["partial_solutions"]) >= b["optimum_placements"]
assert s["config"]["algorithm"]["mode"] == "best"
PY
  pass
else
  fail "bound.json of small_humanoid: $(cat "$tmp/bound.out")"
fi

# check DESCRIPTION -- command...: passes when the command succeeds.
check() {
  local what=$1
  shift 2
  if "$@"; then
    pass
  else
    fail "$what"
  fi
}

# Robot config mistakes are one-line errors naming the joint; a massless robot warns (one line)
# and robot check says stability is not checked.
cat >"$tmp/two.urdf" <<'URDF'
<?xml version="1.0"?>
<robot name="two">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0.25 0 0"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/></joint>
</robot>
URDF
cat >"$tmp/two.yaml" <<YAML
urdf: two.urdf
base_link: base
tool: {link: l2}
planning_joints: [j1]
support_polygon: [[-1, -1], [1, -1], [1, 1], [-1, 1]]
YAML
expect 0 "$tmp/two.yaml: robot 'two' has no mass" -- "$bin" robot check "$tmp/two.yaml"
check "robot check of a massless robot says stability is not checked" -- \
  grep -q "^stability at transport: not checked (the robot has no mass" "$tmp/out"
sed 's/\[j1\]/[j1, j2]/' "$tmp/two.yaml" >"$tmp/mimic.yaml"
expect 2 "$tmp/mimic.yaml: planning joint 'j2' is a URDF mimic joint of 'j1'" -- \
  "$bin" robot check "$tmp/mimic.yaml"
cp "$tmp/two.yaml" "$tmp/locked.yaml"
echo "locked_joints: {j1: 0.0}" >>"$tmp/locked.yaml"
expect 2 "$tmp/locked.yaml: joint 'j1' is both a planning joint and a locked joint" -- \
  "$bin" robot check "$tmp/locked.yaml"
cp "$tmp/two.yaml" "$tmp/acm.yaml"
echo "acm: fast" >>"$tmp/acm.yaml"
expect 2 "$tmp/acm.yaml: key 'acm': unknown name 'fast' (expected sampled | conservative)" -- \
  "$bin" robot check "$tmp/acm.yaml"

# A box target is an obstacle: through the robot, it leaves no valid placement.
cat >"$tmp/hood.yaml" <<YAML
robot: $src/robots/humanoid/robot.yaml
targets: [{name: hood, box: {size: [2, 2, 0.1]}, xyz: [0, 0, 1]}]
placements: {poses: [[0, 0, 0]]}
YAML
expect 2 "$tmp/hood.yaml: none of the 1 placements is valid" -- \
  "$bin" plan "$tmp/hood.yaml" --out "$tmp/o9"

# A given map must match the settings the scenario states.
"$bin" reachmap build "$src/robots/humanoid/robot.yaml" --samples 3000 --resolution 0.2 \
  --directions 8 --out "$tmp/h.pcrm" >/dev/null 2>&1
cat >"$tmp/mapres.yaml" <<YAML
robot: $src/robots/humanoid/robot.yaml
targets: [{rectangle: {size: [0.4, 0.4]}, xyz: [50, 50, 0.8]}]
placements: {poses: [[0, -0.75, 0]]}
algorithm: {target_points: 20}
reachability: {path: h.pcrm, resolution: 0.1}
YAML
"$bin" plan "$tmp/mapres.yaml" --out "$tmp/o10" >"$tmp/out" 2>"$tmp/err"
check "plan mapres.yaml exits 2" -- test $? -eq 2
# (after the status line "loading reachability map ...")
check "plan mapres.yaml names the map and the setting ($(cat "$tmp/err"))" -- \
  test "$(tail -n 1 "$tmp/err")" = "placecover: error: $tmp/h.pcrm: reachability map was built \
with resolution 0.2, but $tmp/mapres.yaml sets reachability.resolution: 0.1 (rebuild the map or \
drop the key)"
no_output_left o9 o10

# Nothing covered: the summary names the phase that came up empty.
sed 's/, resolution: 0.1//' "$tmp/mapres.yaml" >"$tmp/far.yaml"
for mode in best paper; do
  "$bin" plan "$tmp/far.yaml" --mode $mode --out "$tmp/far_$mode" >"$tmp/out" 2>"$tmp/err"
  check "plan far.yaml --mode $mode exits 0" -- test $? -eq 0
  check "plan far.yaml --mode $mode: exit 0 and the reachability phase named ($(cat "$tmp/err"))" \
    -- grep -q "^no target point covered: phase 'reachability relation': no target point" \
    "$tmp/out"
  if [ "$mode" = best ]; then
    check "plan far.yaml --mode best says 'no coverable point', not 'ILP -1'" -- \
      grep -q "; no coverable point, 0 redundant dropped$" "$tmp/out"
  fi
done

# A table top facing down, with a tight tolerance: reachable by position, never by a guard (mode
# best: never with a tool direction of the map either).
cat >"$tmp/away.yaml" <<YAML
robot: $src/robots/humanoid/robot.yaml
targets: [{rectangle: {size: [0.3, 0.3]}, xyz: [0, 0, 0.9], rpy: [3.14159, 0, 0]}]
placements: {poses: [[0, -0.6, 0]]}
task: {normal_tolerance: 0.05}
algorithm: {target_points: 20}
reachability: {resolution: 0.1, samples: 20000}
YAML
for phase in "paper guard sampling" "best reachability relation"; do
  mode=${phase%% *}
  "$bin" plan "$tmp/away.yaml" --mode "$mode" --out "$tmp/away_$mode" >"$tmp/out" 2>&1
  check "plan away.yaml --mode $mode names phase '${phase#* }' ($(tail -n 3 "$tmp/out"))" -- \
    grep -q "^no target point covered: phase '${phase#* }': " "$tmp/out"
done

finish
