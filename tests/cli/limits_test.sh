#!/usr/bin/env bash
# The input-limits policy on the binary (docs/limits.md, issue 12): every bad input below exits 2
# within a time limit, with one printable line on stderr naming the file (and key). Each case
# failed before the policy (exit 3, a hang, silent acceptance or a message naming no file).
# Usage: limits_test.sh PLACECOVER_BINARY SOURCE_DIR
# shellcheck source-path=SCRIPTDIR source=common.sh
. "$(dirname "${BASH_SOURCE[0]}")/common.sh" "$@"

# expect CODE TEXT -- command...: within LIMITS_TEST_TIMEOUT (60) s exit CODE, stderr one line holding TEXT (fixed
# string) and printable ASCII only.
expect() {
  local code=$1 text=$2
  shift 3
  timeout "${LIMITS_TEST_TIMEOUT:-60}" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  local rc=$?
  if [ "$rc" -eq "$code" ] && { [ -z "$text" ] || grep -qF -- "$text" "$tmp/err"; } &&
    [ "$(grep -c . "$tmp/err")" -le 1 ] && ! LC_ALL=C grep -q '[^[:print:]]' "$tmp/err"; then
    pass
  else
    fail "$* -> rc $rc (want $code, '$text'), stderr: $(head -c 400 "$tmp/err")"
  fi
}

humanoid=$src/robots/humanoid/robot.yaml
# scenario NAME [EXTRA YAML]: a valid scenario plus EXTRA (placements and keys can be replaced).
scenario() {
  {
    echo "robot: $humanoid"
    echo "targets: [{rectangle: {size: [1, 1]}, xyz: [0, 0, 0.8]}]"
    if [ -n "${2:-}" ]; then printf '%s\n' "$2"; fi
    if ! grep -q '^placements:' <<<"${2:-}"; then echo "placements: {poses: [[0, -0.75, 0]]}"; fi
  } >"$tmp/$1"
  echo "$tmp/$1"
}
# plan SCENARIO: `placecover plan SCENARIO --out TMP/plan_out` (a command `timeout` can run).
printf '#!/usr/bin/env bash\nexec "%s" plan "$1" --out "%s/plan_out"\n' "$bin" "$tmp" >"$tmp/plan"
chmod +x "$tmp/plan"
plan=$tmp/plan

# A two-link URDF with placeholders MASS ORIGIN BOX RADIUS LOWER UPPER, and its robot config.
cat >"$tmp/two.urdf.in" <<'URDF'
<?xml version="1.0"?>
<robot name="two">
  <link name="base"><inertial><origin xyz="ORIGIN"/><mass value="MASS"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box size="BOX"/></geometry></collision></link>
  <link name="l1"><collision><geometry><sphere radius="RADIUS"/></geometry></collision></link>
  <link name="l2"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="LOWER" upper="UPPER" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
URDF
# robot NAME [sed substitutions]: writes NAME.urdf (defaults substituted after the given ones)
# and NAME.yaml, prints the yaml path.
robot() {
  local name=$1
  shift
  sed "$@" -e 's/MASS/1/; s/ORIGIN/0 0 0/; s/BOX/0.2 0.2 0.2/; s/RADIUS/0.05/; s/LOWER/-1/' \
    -e 's/UPPER/1/' "$tmp/two.urdf.in" >"$tmp/$name.urdf"
  printf 'urdf: %s.urdf\nbase_link: base\ntool: {link: l2}\nplanning_joints: [j1, j2]\n' \
    "$name" >"$tmp/$name.yaml"
  echo "$tmp/$name.yaml"
}
expect 0 "" -- "$bin" robot check "$(robot good)"

# ---- Exit 3 (internal error) on bad input.
printf '? [a, b]\n: 1\n' >"$tmp/complex.yaml"
expect 2 "$tmp/complex.yaml: line 1: a complex key" -- "$bin" robot check "$tmp/complex.yaml"
expect 2 "key 'task': line 4: a complex key" -- "$plan" "$(scenario task.yaml "$(printf 'task:\n  ? [a, b]\n  : 1')")"
robot locked >/dev/null
echo "locked_joints: {? [a, b] : 1}" >>"$tmp/locked.yaml"
expect 2 "$tmp/locked.yaml: key 'locked_joints': line 5: a complex key" -- \
  "$bin" robot check "$tmp/locked.yaml"
# Found by fuzz_scenario: a recursive alias took 23 GB before the OOM killer ended the plan.
expect 2 "key.yaml: line 4: an alias inside the collection it names (a recursive alias)" -- \
  "$plan" "$(scenario key.yaml "$(printf 'task: &t\n  extra: [*t]')")"
expect 2 "/tmp: not a regular file (a directory)" -- "$bin" reachmap info /tmp
expect 2 "key 'algorithm.target_points': must be in [1, 1000000] (docs/limits.md), got 2147483647" -- \
  "$plan" "$(scenario tp.yaml "algorithm: {target_points: 2147483647}")"
expect 2 "key 'algorithm.n_guards': must be in [1, 1000] (docs/limits.md), got 2147483647" -- \
  "$plan" "$(scenario ng.yaml "algorithm: {n_guards: 2147483647}")"
good=$(scenario good.yaml)
expect 2 "--threads: expected a thread count in 0.." -- "$bin" plan "$good" --threads 2147483647

# A map whose header is changed (with a valid checksum) by craft.py FIELD VALUE.
"$bin" reachmap build "$humanoid" --samples 2000 --resolution 0.3 --directions 8 \
  --out "$tmp/h.pcrm" >/dev/null 2>&1
cat >"$tmp/craft.py" <<'PY'
import math, struct, sys
b = bytearray(open(sys.argv[1], "rb").read())
p = 12
p += 4 + struct.unpack_from("<I", b, p)[0]
p += 40
m_max = p
p += 52
dims = p
p += 12
ndirs = struct.unpack_from("<I", b, p)[0]
dirs = p + 4
p += 4 + 24 * ndirs
filled = p
p += 8
p += 4 + 24 * struct.unpack_from("<I", b, p)[0]
raw = p
field = sys.argv[3]
if field == "grid":
    n = int(sys.argv[4])
    struct.pack_into("<iii", b, dims, n, n, n)
    struct.pack_into("<Q", b, filled, n ** 3)
    struct.pack_into("<Q", b, raw, n ** 3 * (1 + ndirs))
elif field == "m_max":
    struct.pack_into("<d", b, m_max, float(sys.argv[4]))
elif field == "direction":
    struct.pack_into("<d", b, dirs + 8, float(sys.argv[4]))
h = 0xCBF29CE484222325
for c in b[:-8]:
    h = ((h ^ c) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
struct.pack_into("<Q", b, len(b) - 8, h)
open(sys.argv[2], "wb").write(b)
PY
python3 "$tmp/craft.py" "$tmp/h.pcrm" "$tmp/grid.pcrm" grid 1290
# (the old parser allocated the claimed 19 GB payload: a 4 GB address space keeps that harmless)
expect 2 "$tmp/grid.pcrm: corrupt header: a grid of 2.14669e+09 voxels is above the limit" -- \
  bash -c 'ulimit -v 4000000; exec "$0" reachmap info "$1"' "$bin" "$tmp/grid.pcrm"

# ---- Hangs on files that are not regular, and on unbounded counts.
mkfifo "$tmp/fifo.yaml" "$tmp/fifo.pcrm" "$tmp/fifo.json"
expect 2 "/dev/zero: not a regular file (a character device)" -- "$bin" robot check /dev/zero
expect 2 "$tmp/fifo.yaml: not a regular file (a FIFO)" -- "$bin" robot check "$tmp/fifo.yaml"
expect 2 "/dev/zero: not a regular file (a character device)" -- "$bin" reachmap info /dev/zero
expect 2 "$tmp/fifo.pcrm: not a regular file (a FIFO)" -- "$bin" reachmap info "$tmp/fifo.pcrm"
expect 2 "/dev/zero: not a regular file (a character device)" -- \
  "$bin" report /dev/zero --out "$tmp/r.html"
expect 2 "$tmp/fifo.json: not a regular file (a FIFO)" -- \
  "$bin" report "$tmp/fifo.json" --out "$tmp/r.html"
printf 'urdf: /dev/zero\nbase_link: base\ntool: {link: l2}\nplanning_joints: [j1]\n' \
  >"$tmp/zero_urdf.yaml"
expect 2 "/dev/zero: not a regular file (a character device)" -- \
  "$bin" robot check "$tmp/zero_urdf.yaml"
expect 2 "key 'reachability.path': /dev/urandom: not a regular file (a character device)" -- \
  "$plan" "$(scenario urandom.yaml "reachability: {path: /dev/urandom}")"
expect 2 "key 'reachability.path': $tmp/fifo.pcrm: not a regular file (a FIFO)" -- \
  "$plan" "$(scenario fifomap.yaml "reachability: {path: $tmp/fifo.pcrm}")"
expect 2 "/dev/zero: not a regular file (a character device)" -- \
  "$plan" "$(scenario zeromesh.yaml "environment: [{mesh: /dev/zero}]")"
expect 2 "key 'placements.grid[0]': 8e+18 poses" -- \
  "$plan" "$(scenario fine.yaml "placements: {grid: [{min: [0, 0], max: [1, 1], spacing: 1.0e-9}]}")"
expect 2 "key 'placements.grid[0]': 3200320008 poses" -- \
  "$plan" "$(scenario wide.yaml "placements: {grid: [{min: [-1.0e4, -1.0e4], max: [1.0e4, 1.0e4]}]}")"
expect 2 "key 'placements.grid[0]': 2147483647 poses" -- \
  "$plan" "$(scenario yaw.yaml "placements: {grid: [{min: [0, 0], max: [0, 0], yaw_count: 2147483647}]}")"
expect 2 "key 'reachability.samples': must be in [1, 1000000000]" -- \
  "$plan" "$(scenario samples.yaml "reachability: {samples: 2147483647}")"
python3 - "$tmp/poses.yaml" "$humanoid" <<'PY'
import sys
with open(sys.argv[1], "w") as f:
    f.write("robot: %s\ntargets: [{rectangle: {size: [1, 1]}}]\nplacements:\n  poses:\n" % sys.argv[2])
    f.write("    - [0, 0, 0]\n" * 1000000)
PY
expect 2 "key 'placements.poses': 1000000 candidate poses in all are above the limit of 200000" -- \
  "$plan" "$tmp/poses.yaml"

# ---- Values that were accepted silently.
expect 2 "<mass value=\"nan\">: expected a finite number" -- "$bin" robot check "$(robot m1 -e 's/MASS/nan/')"
expect 2 "<mass value=\"inf\">: expected a finite number" -- "$bin" robot check "$(robot m2 -e 's/MASS/inf/')"
expect 2 "link 'base' <inertial> <origin xyz=\"nan 0 0\">: expected a finite number" -- \
  "$bin" robot check "$(robot o1 -e 's/ORIGIN/nan 0 0/')"
for box in "nan 1 1" "-1 1 1" "0 1 1"; do
  expect 2 "<box size=\"$box\">: " -- "$bin" robot check "$(robot b1 -e "s/BOX/$box/")"
done
expect 2 "<sphere radius=\"-1\">: must be > 0" -- "$bin" robot check "$(robot s1 -e 's/RADIUS/-1/')"
python3 - "$tmp/nan.stl" <<'PY'
import struct, sys
tri = [0, 0, 1, float("nan"), 0, 0, 1, 0, 0, 0, 1, 0]
open(sys.argv[1], "wb").write(b" " * 80 + struct.pack("<I12fH", 1, *tri, 0))
PY
expect 2 "$tmp/nan.stl: vertex 0 (" -- "$plan" "$(scenario nanmesh.yaml "environment: [{mesh: nan.stl}]")"
cp "$tmp/nan.stl" "$tmp/m.stl"
expect 2 "<mesh scale=\"nan 1 1\">: expected a finite number" -- \
  "$bin" robot check "$(robot ms -e 's|<sphere radius="RADIUS"/>|<mesh filename="m.stl" scale="nan 1 1"/>|')"
robot couple >/dev/null
sed -i 's/\[j1, j2\]/[j1]/' "$tmp/couple.yaml"
printf 'couplings:\n  - {joint: j2, terms: {j1: 0.5}}\n  - {joint: j2, terms: {j1: -1}}\n' \
  >>"$tmp/couple.yaml"
expect 2 "$tmp/couple.yaml: joint 'j2' has two couplings" -- "$bin" robot check "$tmp/couple.yaml"
robot dup >/dev/null
echo "base_link: l1" >>"$tmp/dup.yaml"
expect 2 "$tmp/dup.yaml: key 'base_link' is given twice (lines 2 and 5)" -- \
  "$bin" robot check "$tmp/dup.yaml"
robot docs >/dev/null
printf -- '---\nbase_link: l1\n' >>"$tmp/docs.yaml"
expect 2 "$tmp/docs.yaml: holds 2 YAML documents (a second one starts at line 6); expected one" -- \
  "$bin" robot check "$tmp/docs.yaml"
expect 2 "--seed: expected a seed in 0..18446744073709551615 (docs/limits.md), got '-1'" -- \
  "$bin" plan "$good" --seed -1
expect 2 "--threads: expected a thread count in 0.." -- "$bin" plan "$good" --threads -1
python3 "$tmp/craft.py" "$tmp/h.pcrm" "$tmp/nan_m.pcrm" m_max nan
expect 2 "$tmp/nan_m.pcrm: corrupt header: max manipulability nan" -- \
  "$bin" reachmap info "$tmp/nan_m.pcrm"
python3 "$tmp/craft.py" "$tmp/h.pcrm" "$tmp/nan_d.pcrm" direction nan
expect 2 "$tmp/nan_d.pcrm: corrupt header: a direction is not finite" -- \
  "$bin" reachmap info "$tmp/nan_d.pcrm"
expect 2 "--samples: expected a sample count in 1..1000000000" -- \
  "$bin" reachmap build "$humanoid" --samples 18446744073709551615 --out "$tmp/wrap.pcrm"
expect 2 "--resolution: expected a resolution >= 0.001 m" -- \
  "$bin" reachmap build "$humanoid" --samples 2000 --resolution 1e-7 --out "$tmp/empty.pcrm"
if [ -e "$tmp/wrap.pcrm" ] || [ -e "$tmp/empty.pcrm" ]; then
  fail "a refused reachmap build wrote its map"
else
  pass
fi

# ---- Fuzz findings of issue 22 (docs/limits.md, "Geometry and robot numbers", "Text encoding").
# A 1e300 environment box aborted in FCL's GJK (SIGABRT) in mode best's clearance query; a box or
# rectangle 1e30 m long was planned.
expect 2 "key 'environment[0].box.size[0]': must be in (0, 10000] (m; docs/limits.md), got 1e+300" -- \
  "$plan" "$(scenario box300.yaml "environment: [{box: {size: [1.0e300, 1.0e300, 1.0e300]}, xyz: [0, 3, 0]}]")"
expect 2 "key 'targets[0].rectangle.size[1]': must be in (0, 10000] (m; docs/limits.md), got 1e+30" -- \
  "$plan" "$(printf 'robot: %s\ntargets: [{rectangle: {size: [1, 1.0e30]}}]\nplacements: {poses: [[0, -0.75, 0]]}\n' "$humanoid" >"$tmp/rect30.yaml"; echo "$tmp/rect30.yaml")"
expect 2 "key 'environment[0].xyz[2]': must be in [-10000, 10000] (m; docs/limits.md), got -1e+300" -- \
  "$plan" "$(scenario xyz300.yaml "environment: [{box: {size: [1, 1, 1]}, xyz: [0, 0, -1.0e300]}]")"
expect 2 "key 'placements.poses[0][1]': must be in [-10000, 10000] (m; docs/limits.md), got 1e+30" -- \
  "$plan" "$(scenario pose30.yaml "placements: {poses: [[0, 1.0e30, 0]]}")"
# The extremes inside the ranges: a 10 km box 1 m from the robot, with the largest clearances, in
# mode best (distance queries of the clearance) and mode paper, plans without an abort.
# plans NAME CODES EXTRA: the scenario plans with an exit code in CODES ("0" or "0|2": a clean
# refusal, no abort) and, on 0, writes solution.json.
plans() {
  timeout "${LIMITS_TEST_TIMEOUT:-60}" "$bin" plan "$(scenario "$1.yaml" "$3")" --out "$tmp/$1" \
    >/dev/null 2>"$tmp/err" </dev/null
  local rc=$?
  if [[ "$rc" =~ ^($2)$ ]] && { [ "$rc" -ne 0 ] || [ -s "$tmp/$1/solution.json" ]; } &&
    ! grep -q "internal error" "$tmp/err"; then
    pass
  else
    fail "$1 -> rc $rc (want $2), stderr: $(tail -c 400 "$tmp/err")"
  fi
}
big="{box: {size: [10000, 10000, 10000]}"
for mode in best paper; do
  plans "near_$mode" 0 "environment: [$big, xyz: [0, 5001, 0], clearance: 0.01}]
task: {clearance: 0.05}
algorithm: {mode: $mode, target_points: 50}"
  plans "far_$mode" 0 "environment: [$big, xyz: [-10000, 10000, 10000]}]
task: {clearance: 0.05}
algorithm: {mode: $mode, target_points: 50}"
  plans "wide_$mode" "0|2" "environment: [$big, xyz: [0, 5001, 0], clearance: 10}]
task: {clearance: 10}
algorithm: {mode: $mode, target_points: 50}"
done
# A UTF-16 scenario planned, then failed writing solution.json (exit 3).
python3 -c 'import sys; open(sys.argv[2], "wb").write(open(sys.argv[1]).read().encode("utf-16"))' \
  "$good" "$tmp/u16.yaml"
rm -rf "$tmp/plan_out"
expect 2 "$tmp/u16.yaml: not UTF-8 text: a UTF-16 byte order mark (save it as UTF-8; docs/limits.md)" -- \
  "$plan" "$tmp/u16.yaml"
if [ -e "$tmp/plan_out/solution.json" ]; then fail "a refused UTF-16 scenario wrote solution.json"; else pass; fi
robot u16robot >/dev/null
python3 -c 'import sys; p = sys.argv[1]; open(p, "wb").write(open(p).read().encode("utf-16"))' \
  "$tmp/u16robot.yaml"
expect 2 "$tmp/u16robot.yaml: not UTF-8 text: a UTF-16 byte order mark" -- \
  "$bin" robot check "$tmp/u16robot.yaml"
python3 -c 'import sys; open(sys.argv[1], "wb").write("{\"a\": 1}".encode("utf-16"))' "$tmp/u16.json"
expect 2 "$tmp/u16.json: malformed JSON: " -- "$bin" report "$tmp/u16.json" --out "$tmp/u16.html"
expect 2 "<box size=\"1e30 1 1\">: must be within +-10000 (m; docs/limits.md)" -- \
  "$bin" robot check "$(robot b30 -e 's/BOX/1e30 1 1/')"
expect 2 "<mass value=\"1e30\">: must be within +-1e+06 (kg; docs/limits.md)" -- \
  "$bin" robot check "$(robot m30 -e 's/MASS/1e30/')"
robot pay >/dev/null
echo "payload: {mass: 1.0e30}" >>"$tmp/pay.yaml"
expect 2 "$tmp/pay.yaml: key 'payload.mass': must be in [0, 1e+06] (kg; docs/limits.md), got 1e+30" -- \
  "$bin" robot check "$tmp/pay.yaml"
# CLI numbers: --runs 2147483647 ran until stopped; --coverage nan and --time-limit 1e300 passed.
expect 2 "--runs: expected a run count in 1..100000 (docs/limits.md), got '2147483647'" -- \
  "$bin" evaluate "$good" --runs 2147483647 --out "$tmp/eval_runs"
expect 2 "--coverage: expected a fraction in (0, 1] (docs/limits.md), got 'nan'" -- \
  "$bin" evaluate "$good" --runs 1 --coverage nan --out "$tmp/eval_nan"
expect 2 "--time-limit: expected a time limit in (0, 1e+06] (s; docs/limits.md), got '1e300'" -- \
  "$bin" bound "$good" --time-limit 1e300
expect 2 "--at: expected a coordinate in [-10000, 10000] (m; docs/limits.md), got '1e300'" -- \
  "$bin" reachmap slice "$tmp/h.pcrm" --at 1e300 --out "$tmp/slice.svg"

# ---- Messages that named no file or key, or misnamed the problem.
expect 2 "key 'reachability.samples': must be in [1, 1000000000] (docs/limits.md), got 0" -- \
  "$plan" "$(scenario zero.yaml "reachability: {samples: 0}")"
expect 2 "key 'algorithm.edge_check_step': must be in [0.0001, 1]" -- \
  "$plan" "$(scenario step.yaml "algorithm: {edge_check_step: 1.0e-300}")"
expect 2 "huge.urdf: joint 'j1' <limit lower=\"-1e300\">: must be within +-10000" -- \
  "$bin" reachmap build "$(robot huge -e 's/LOWER/-1e300/; s/UPPER/1e300/')" --samples 2000 \
  --out "$tmp/huge.pcrm"
mkdir "$tmp/dir.yaml"
expect 2 "$tmp/dir.yaml: not a regular file (a directory)" -- "$bin" robot check "$tmp/dir.yaml"
printf 'robot: x\n\001\002\177: 3\n' >"$tmp/binary.yaml"
expect 2 "$tmp/binary.yaml: unknown key '\\x01\\x02\\x7F'" -- "$plan" "$tmp/binary.yaml"
printf 'robot: x\n\001\002\377: 3\n' >"$tmp/binary8.yaml"
expect 2 "$tmp/binary8.yaml: not UTF-8 text: byte 0xFF at offset 11 is not valid UTF-8" -- \
  "$plan" "$tmp/binary8.yaml"

finish
