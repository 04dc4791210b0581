# Sourced by the tests of tests/cli (usage of each: TEST.sh PLACECOVER_BINARY SOURCE_DIR): $bin and
# $src from the command line, a scratch folder $tmp removed at exit, a cache folder of its own,
# and the count of checks that `finish` reports.
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export PLACECOVER_CACHE_DIR="$tmp/cache"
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
