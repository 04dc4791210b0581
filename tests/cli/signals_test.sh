#!/usr/bin/env bash
# Interruption, safe writes and the message contract of the CLI, run on the binary:
# SIGINT/SIGTERM during plan/evaluate keep the work done (exit 130/143, "interrupted": true), a
# second signal ends the process at once; --out never replaces a device node, FIFO, folder or
# link; a scenario name never escapes out/; orphan temp files are removed; the last stderr line
# of a failing run is the error.
# Usage: signals_test.sh PLACECOVER_BINARY SOURCE_DIR
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"
small="$src/scenarios/small_humanoid/scenario.yaml"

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

# run_failing CODE -- command...: runs it; passes when it exits CODE; stderr in $tmp/err.
run_failing() {
  local code=$1
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  check "$* exits $code (got $rc; stderr: $(cat "$tmp/err"))" -- test "$rc" -eq "$code"
}

# last_line_is TEXT: the last stderr line of the last run_failing is exactly TEXT.
last_line_is() {
  check "last stderr line is '$1' (stderr: $(cat "$tmp/err"))" -- \
    test "$(tail -n 1 "$tmp/err")" = "$1"
}

# The humanoid conveyor with a small map (built in a fraction of a second): planning takes
# seconds, mode best spends them verifying before the first partial solution.
sed -e "s#robot: ../../robots#robot: $src/robots#" -e 's/resolution: 0.05/resolution: 0.1/' \
  -e 's/samples: 2000000/samples: 20000/' -e 's/directions: 48/directions: 16/' \
  "$src/scenarios/humanoid_conveyor/scenario.yaml" >"$tmp/conveyor.yaml"

# signal_run TRIGGER DELAY SIGNALS OUT -- command...: starts the command, waits for a stderr line
# containing TRIGGER, sleeps DELAY s, sends SIGNALS (comma-separated, back to back) and waits.
# Writes "returncode latency_s" to OUT and stderr to OUT.err.
signal_run() {
  local trigger=$1 delay=$2 signals=$3 out=$4
  shift 5
  python3 - "$trigger" "$delay" "$signals" "$out" "$@" <<'PY'
import signal, subprocess, sys, threading, time
trigger, delay, sigs, out, cmd = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5:]
def default_signals():  # a background job may inherit SIGINT ignored
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                     preexec_fn=default_signals)
seen = threading.Event()
lines = []
def read():
    for raw in p.stderr:
        lines.append(raw.decode(errors="replace"))
        if trigger in lines[-1]:
            seen.set()
threading.Thread(target=read, daemon=True).start()
if not seen.wait(120):
    p.kill()
    sys.exit("trigger '%s' never seen: %s" % (trigger, "".join(lines)))
time.sleep(delay)
t0 = time.monotonic()
for name in sigs.split(","):
    p.send_signal(getattr(signal, name))
rc = p.wait(120)
latency = time.monotonic() - t0
time.sleep(0.1)
open(out, "w").write("%d %.3f\n" % (rc, latency))
open(out + ".err", "w").write("".join(lines))
PY
}

# solution_ok FILE INTERRUPTED MIN_PARTIALS: valid solution JSON with that flag and count.
solution_ok() {
  python3 - "$@" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["interrupted"] is (sys.argv[2] == "true"), d["interrupted"]
n = len(d["partial_solutions"])
assert n >= int(sys.argv[3]) and d["metrics"]["partial_solutions"] == n, n
assert d["metrics"]["covered_points"] <= d["metrics"]["target_points"]
PY
}

# 1. SIGINT while mode best verifies (before the first partial solution): exit 130.
signal_run "valid candidate poses" 1.5 SIGINT "$tmp/int.run" -- \
  "$bin" plan "$tmp/conveyor.yaml" --out "$tmp/int"
read -r rc latency <"$tmp/int.run" || rc=x
check "plan + SIGINT exits 130 (got $rc; $(tail -n 2 "$tmp/int.run.err"))" -- test "$rc" = 130
check "plan + SIGINT: solution.json valid, interrupted" -- solution_ok "$tmp/int/solution.json" true 0
check "plan + SIGINT: last stderr line says interrupted ($(tail -n 1 "$tmp/int.run.err"))" -- \
  grep -q "^placecover: interrupted by SIGINT (stopped after [0-9.]* s): kept [0-9]* partial \
solutions" <(tail -n 1 "$tmp/int.run.err")
check "plan + SIGINT stops within 3 s (took $latency s)" -- \
  python3 -c "import sys; sys.exit(float('$latency') >= 3.0)"
echo "SIGINT during verification: stopped after $latency s"

# 2. SIGTERM in mode paper once the first partial solution is reported: it is kept, exit 143.
signal_run "placement 1:" 0 SIGTERM "$tmp/term.run" -- \
  "$bin" plan "$tmp/conveyor.yaml" --mode paper --out "$tmp/term"
read -r rc latency <"$tmp/term.run" || rc=x
check "plan + SIGTERM exits 143 (got $rc; $(tail -n 2 "$tmp/term.run.err"))" -- test "$rc" = 143
check "plan + SIGTERM keeps the partial solutions done" -- \
  solution_ok "$tmp/term/solution.json" true 1
check "plan + SIGTERM: last stderr line says interrupted" -- \
  grep -q "^placecover: interrupted by SIGTERM" <(tail -n 1 "$tmp/term.run.err")
echo "SIGTERM during planning: stopped after $latency s"

# 3. A second signal ends the process at once (killed by it: a negative return code).
signal_run "valid candidate poses" 0.5 SIGINT,SIGTERM "$tmp/twice.run" -- \
  "$bin" plan "$tmp/conveyor.yaml" --out "$tmp/twice"
read -r rc latency <"$tmp/twice.run" || rc=x
check "plan + SIGINT + SIGTERM is killed by the second signal (got $rc)" -- \
  test "$rc" = -15 -o "$rc" = -2

# 4. evaluate + SIGINT after the first run: the runs done and their summary, exit 130.
signal_run "run 1/40" 0 SIGINT "$tmp/eval.run" -- \
  "$bin" evaluate "$tmp/conveyor.yaml" --mode paper --runs 40 --out "$tmp/eval"
read -r rc latency <"$tmp/eval.run" || rc=x
check "evaluate + SIGINT exits 130 (got $rc; $(tail -n 2 "$tmp/eval.run.err"))" -- test "$rc" = 130
check "evaluate + SIGINT: summary.json of the finished runs, interrupted" -- \
  python3 - "$tmp/eval" <<'PY'
import json, sys
d = json.load(open(sys.argv[1] + "/summary.json"))
assert d["interrupted"] is True and 1 <= d["runs"] < 40 and len(d["seeds"]) == d["runs"], d["runs"]
rows = open(sys.argv[1] + "/runs.csv").read().splitlines()
assert len(rows) == d["runs"] + 1, len(rows)
s = json.load(open(sys.argv[1] + "/run_000/solution.json"))
assert s["interrupted"] is False and len(s["partial_solutions"]) >= 1
PY
check "evaluate + SIGINT: last stderr line says interrupted ($(tail -n 1 "$tmp/eval.run.err"))" -- \
  grep -q "^placecover: interrupted by SIGINT (stopped after [0-9.]* s): kept [0-9]* of 40 runs" \
  <(tail -n 1 "$tmp/eval.run.err")

# 5. Writes: never onto a device node, FIFO, folder or link; nothing written before refusing.
run_failing 2 -- "$bin" plan "$small" --out /dev/null
last_line_is "placecover: error: /dev/null: is a device node, not a folder (cannot write \
/dev/null/solution.json)"
mkdir -p "$tmp/fifo"
mkfifo "$tmp/fifo/solution.json"
run_failing 2 -- "$bin" plan "$small" --out "$tmp/fifo"
last_line_is "placecover: error: $tmp/fifo/solution.json: refusing to replace a FIFO (not a \
regular file)"
check "the FIFO is still a FIFO, no temp file beside it" -- \
  test -p "$tmp/fifo/solution.json" -a "$(ls "$tmp/fifo" | wc -l)" -eq 1
mkfifo "$tmp/map.fifo"
run_failing 2 -- "$bin" reachmap build "$src/robots/humanoid/robot.yaml" --samples 1000 \
  --resolution 0.2 --out "$tmp/map.fifo"
last_line_is "placecover: error: $tmp/map.fifo: refusing to replace a FIFO (not a regular file)"
mkdir -p "$tmp/link"
echo keep >"$tmp/target.json"
ln -s "$tmp/target.json" "$tmp/link/solution.json"
run_failing 2 -- "$bin" plan "$small" --out "$tmp/link"
last_line_is "placecover: error: $tmp/link/solution.json: refusing to replace a symbolic link \
(not a regular file)"
check "the link and its target are untouched" -- \
  test -L "$tmp/link/solution.json" -a "$(cat "$tmp/target.json")" = keep
mkdir -p "$tmp/dir/solution.json"
run_failing 2 -- "$bin" plan "$small" --out "$tmp/dir"
last_line_is "placecover: error: $tmp/dir/solution.json: refusing to replace a folder (not a \
regular file)"

# Orphan temp files of solution.json are removed (dead writer; a reused pid: this shell's pid,
# written before the shell started), a live writer's fresh one and other files' are kept.
mkdir -p "$tmp/orphans"
touch "$tmp/orphans/solution.json.tmp.99999999" "$tmp/orphans/other.json.tmp.99999999" \
  "$tmp/orphans/solution.json.tmp.$$"
touch -d '2000-01-01' "$tmp/orphans/solution.json.tmp.1"
"$bin" plan "$small" --out "$tmp/orphans" >/dev/null 2>&1
left=$(cd "$tmp/orphans" && LC_ALL=C ls | tr '\n' ' ')
check "orphan temp files removed, others kept: $left" -- \
  test "$left" = "other.json.tmp.99999999 solution.json solution.json.tmp.$$ "

# A failing rename names its reason (was "cannot replace file: Success"), leaves no temp file.
if strace -f -o /dev/null -e trace=none true 2>/dev/null; then
  mkdir -p "$tmp/rename"
  run_failing 2 -- strace -f -o /dev/null -e trace=rename,renameat,renameat2 \
    -e inject=rename,renameat,renameat2:error=EXDEV "$bin" plan "$small" --out "$tmp/rename"
  last_line_is "placecover: error: $tmp/rename/solution.json: cannot replace file: Invalid \
cross-device link"
  check "no temp file left after the failed rename: $(ls "$tmp/rename")" -- \
    test "$(ls "$tmp/rename" | wc -l)" -eq 0
else
  echo "SKIPPED: strace cannot trace here (rename fault injection)"
fi

# 6. A scenario name used as the default output folder stays below out/.
mkdir -p "$tmp/work/a/b"
sed -e "s#robot: ../../robots#robot: $src/robots#" -e 's#^name: .*#name: ../../x#' "$small" \
  >"$tmp/escape.yaml"
(cd "$tmp/work/a/b" && "$bin" plan "$tmp/escape.yaml" >/dev/null 2>&1)
check "name ../../x writes out/x/solution.json" -- test -f "$tmp/work/a/b/out/x/solution.json"
check "name ../../x does not escape out/" -- test ! -e "$tmp/work/a/x" -a ! -e "$tmp/work/x"
(cd "$tmp/work" && "$bin" evaluate "$tmp/escape.yaml" --runs 1 >/dev/null 2>&1)
check "evaluate: name ../../x writes out/x-eval/summary.json" -- \
  test -f "$tmp/work/out/x-eval/summary.json"

# 7. Messages: the last stderr line of a failing run is the error, after any status lines.
"$bin" reachmap build "$src/robots/humanoid/robot.yaml" --samples 3000 --resolution 0.2 \
  --directions 8 --out "$tmp/h.pcrm" >/dev/null 2>&1
cat >"$tmp/mapres.yaml" <<YAML
robot: $src/robots/humanoid/robot.yaml
targets: [{rectangle: {size: [0.4, 0.4]}, xyz: [50, 50, 0.8]}]
placements: {poses: [[0, -0.75, 0]]}
reachability: {path: h.pcrm, resolution: 0.1}
YAML
run_failing 2 -- "$bin" plan "$tmp/mapres.yaml" --out "$tmp/m1"
check "a status line came first (so the contract matters): $(head -n 1 "$tmp/err")" -- \
  grep -q "^loading reachability map" "$tmp/err"
check "the last line is the error ($(tail -n 1 "$tmp/err"))" -- \
  grep -q "^placecover: error: $tmp/h.pcrm: reachability map was built with resolution 0.2" \
  <(tail -n 1 "$tmp/err")
check "no line but the last says error" -- test "$(grep -c "error" "$tmp/err")" -eq 1
run_failing 2 -- "$bin" frobnicate
last_line_is "placecover: error: unknown subcommand 'frobnicate' (expected robot, reachmap, \
plan, report, export, evaluate, bound; run with --help for usage)"
run_failing 2 -- "$bin" reachmap frobnicate
last_line_is "placecover: error: unknown subcommand 'frobnicate' (expected build, info, slice; \
run with --help for usage)"
run_failing 2 -- "$bin" evaluate "$small" --runs 0
last_line_is "placecover: error: --runs: expected a run count in 1..100000 (docs/limits.md), got \
'0' (run with --help for usage)"
bad=$(printf '%s/bad\001\377name.yaml' "$tmp")
run_failing 2 -- "$bin" plan "$bad"
check "raw bytes of a path are escaped in the error line ($(tail -n 1 "$tmp/err"))" -- \
  grep -q 'bad\\x01\\xffname.yaml' <(tail -n 1 "$tmp/err")
check "one stderr line for an unreadable scenario" -- test "$(wc -l <"$tmp/err")" -eq 1

finish
