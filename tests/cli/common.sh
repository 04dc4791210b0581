# Sourced by the tests of tests/cli (usage of each: TEST.sh PLACECOVER_BINARY SOURCE_DIR): $bin and
# $src from the command line, a scratch folder $tmp removed at exit, a cache folder of its own,
# and the count of checks that `finish` reports.
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PLACECOVER_CACHE_DIR="$tmp/cache"
models=${PLACECOVER_MODELS_DIR:-$src/../shared/models}
passed=0
failed=0

# pass: one check passed. fail MESSAGE: one check failed; prints "FAIL: MESSAGE".
pass() { passed=$((passed + 1)); }
fail() {
  failed=$((failed + 1))
  echo "FAIL: $*"
}

# finish: prints the counts; its status (the script's last) is 0 only when no check failed.
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}

# small SCENARIO: a copy with few target points and placements and a coarse map, paths absolute.
small() {
  python3 - "$src/scenarios/$1/scenario.yaml" "$tmp/$1.yaml" <<'PY'
import os, sys, yaml
src, dst = sys.argv[1:]
base = os.path.dirname(os.path.abspath(src))
s = yaml.safe_load(open(src))
def fix(o):
    if isinstance(o, dict):
        for k, v in o.items():
            if k in ("mesh", "robot") and isinstance(v, str) and not os.path.isabs(v):
                o[k] = os.path.join(base, v)
            else:
                fix(v)
    elif isinstance(o, list):
        for v in o:
            fix(v)
fix(s)
a = s.setdefault("algorithm", {})
a["target_points"] = 12
a["max_placements"] = 2
r = s.setdefault("reachability", {})
r["samples"] = 20000
r["resolution"] = max(r.get("resolution", 0.1), 0.1)
yaml.safe_dump(s, open(dst, "w"))
PY
}

# bundled: the bundled scenarios whose robot is here (fetch_table and tiago_hood need the shared
# models folder, $models).
bundled() {
  local s
  for s in small_humanoid humanoid_conveyor manlift_facade fetch_table tiago_hood; do
    case $s in
      fetch_table) [ -f "$models/fetch/fetch.urdf" ] || continue ;;
      tiago_hood) [ -f "$models/tiago/tiago_no_hand.urdf" ] || continue ;;
    esac
    echo "$s"
  done
}
