#!/usr/bin/env bash
# `placecover report` on bad input: exit 2, one line on stderr naming the file, no output file.
# Usage: report_cli_test.sh PLACECOVER_BINARY SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

# expect CODE PATTERN OUTPUT -- command...: exit code, one stderr line matching PATTERN, and
# OUTPUT (a file) absent afterwards unless CODE is 0.
expect() {
  local code=$1 pattern=$2 output=$3
  shift 4
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  local lines
  lines=$(grep -c . "$tmp/err")
  local ok=1
  [ "$rc" -eq "$code" ] || ok=0
  grep -q -- "$pattern" "$tmp/err" || ok=0
  [ "$lines" -le 1 ] || ok=0
  if [ "$code" -ne 0 ] && [ -e "$output" ]; then ok=0; fi
  if [ "$ok" -eq 1 ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $* -> rc $rc (want $code), stderr: $(cat "$tmp/err"), output exists: $([ -e "$output" ] && echo yes || echo no)"
  fi
}

mkdir -p "$tmp/missing" "$tmp/bad" "$tmp/wrong" "$tmp/noscen" "$tmp/nobundle"
expect 2 "$tmp/missing/solution.json: cannot open file" "$tmp/missing/report.html" -- \
  "$bin" report "$tmp/missing/solution.json"
printf '{"format": "placecover-solution", "metrics": ' >"$tmp/bad/solution.json"
expect 2 "$tmp/bad/solution.json: malformed JSON" "$tmp/bad/report.html" -- \
  "$bin" report "$tmp/bad/solution.json"
printf '{"format": "placecover-solution", "version": 1}\n' >"$tmp/wrong/solution.json"
expect 2 "$tmp/wrong/solution.json: missing key" "$tmp/wrong/report.html" -- \
  "$bin" report "$tmp/wrong/solution.json"
expect 2 "$tmp/wrong/solution.json: missing key" "$tmp/wrong/x.html" -- \
  "$bin" report "$tmp/wrong/solution.json" --out "$tmp/wrong/x.html"
printf '{"format": "placecover-solution", "scenario": {"file": "%s"}}\n' "$tmp/none.yaml" \
  >"$tmp/noscen/solution.json"
expect 2 "scenario file '$tmp/none.yaml' not found" "$tmp/noscen/report.html" -- \
  "$bin" report "$tmp/noscen/solution.json"
expect 2 "run with --help" "$tmp/report.html" -- "$bin" report
# A good solution but no viewer bundle: exit 2 and the hint to run the set-up script.
"$bin" plan "$src/scenarios/small_humanoid/scenario.yaml" --out "$tmp/nobundle" >/dev/null 2>&1
expect 2 "scripts/setup.sh" "$tmp/nobundle/report.html" -- \
  env PLACECOVER_VIEWER_BUNDLE="$tmp/none.js" "$bin" report "$tmp/nobundle/solution.json"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
