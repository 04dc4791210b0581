#!/usr/bin/env bash
# Command-line contract: exit codes, one-line errors naming the file, no output on failure.
# Usage: cli_test.sh PLACECOVER_BINARY SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PLACECOVER_CACHE_DIR="$tmp/cache"
passed=0
failed=0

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
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $* -> rc $rc (want $code), stderr: $(cat "$tmp/err")"
  fi
}

# no_output_left DIR...: none of the output folders exists after the failed commands.
no_output_left() {
  local d
  for d in "$@"; do
    if [ -e "$tmp/$d" ]; then
      failed=$((failed + 1))
      echo "FAIL: output $d left behind after an error"
    else
      passed=$((passed + 1))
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
  passed=$((passed + 1))
else
  failed=$((failed + 1))
  echo "FAIL: plan on small_humanoid did not write exactly solution.json"
fi

# Strategy names and the bound command.
sed 's/colour: red/algorithm: {selector: fastest}/' "$tmp/unknown.yaml" >"$tmp/badsel.yaml"
expect 2 "$tmp/badsel.yaml: key 'algorithm.selector': unknown name 'fastest'" -- \
  "$bin" plan "$tmp/badsel.yaml" --out "$tmp/o5"
expect 2 "run with --help" -- "$bin" plan "$src/scenarios/small_humanoid/scenario.yaml" \
  --mode fast --out "$tmp/o6"
expect 2 "coverage: expected a fraction in (0, 1], got 1.5" -- \
  "$bin" bound "$src/scenarios/small_humanoid/scenario.yaml" --coverage 1.5 --out "$tmp/o7"
expect 2 "time-limit: expected > 0 s" -- \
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
  passed=$((passed + 1))
else
  failed=$((failed + 1))
  echo "FAIL: bound.json of small_humanoid: $(cat "$tmp/bound.out")"
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
