#!/usr/bin/env bash
# ASan + UBSan build of the fast unit-test binaries, run under ctest; fails on any sanitizer
# report (abort_on_error / halt_on_error), leak or test failure. The README's CI extra step
# (scripts/ci_extra.sh) runs it.
#
#   scripts/sanitize.sh            configure build-asan, build the unit tests, run them
#   SANITIZE_BUILD_DIR=DIR         build folder (default build-asan)
#   SANITIZE_CXX=COMPILER          default clang++-14 (compiles these TUs 1.1-3x faster than g++-12
#                                  with the sanitizers, in half the memory); g++ works as well
#   SANITIZE_JOBS=N                build and ctest parallelism (default nproc)
#   SANITIZE_TESTS="dir ..."       tests/<dir> folders to build and run (default below)
#   SANITIZE_FUZZ=1                also configure the libFuzzer harnesses (PLACECOVER_FUZZ=ON, the
#                                  libraries get coverage instrumentation), so that
#                                  `FUZZ_BUILD_DIR=<this folder> FUZZ_CONFIGURED=1 scripts/fuzz.sh`
#                                  builds only the harnesses on these libraries (scripts/ci_extra.sh:
#                                  one sanitizer build of the libraries instead of two)
#
# Only the layers' unit tests are built (no CLI, benchmarks, Python module, placement/report
# end-to-end tests), with -O1 -gline-tables-only: line numbers in reports, fast compiles. ccache
# is used when installed (a warm cache turns the build into a relink).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${SANITIZE_BUILD_DIR:-build-asan}
cxx=${SANITIZE_CXX:-clang++-14}
jobs=${SANITIZE_JOBS:-$(nproc)}
read -r -a dirs <<<"${SANITIZE_TESTS:-geometry robot io reachability collision constraints coverage pipeline}"

# One sanitizer environment for discovery (gtest_discover_tests runs each binary at build time)
# and for the run. Third-party leaks only are suppressed (tests/sanitize/lsan.supp).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_init_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

targets=()
for d in "${dirs[@]}"; do
  [[ -f tests/$d/CMakeLists.txt ]] || continue
  # Every test binary the folder defines (placecover_add_test(NAME ...)).
  while read -r t; do targets+=("$t"); done < <(
    sed -n 's/^[[:space:]]*placecover_add_test(\([A-Za-z0-9_]*\).*/\1/p' "tests/$d/CMakeLists.txt")
done
if [[ ${#targets[@]} -eq 0 ]]; then
  echo "sanitize.sh: no test binaries found in tests/{${dirs[*]}}" >&2
  exit 2
fi

# Line tables only (enough for symbolized reports); clang does not know g++'s -Wno-restrict.
debug=-g1
extra=
if [[ $cxx == *clang* ]]; then
  debug=-gline-tables-only
  extra=-Wno-unknown-warning-option
fi

fuzz=()
if [[ ${SANITIZE_FUZZ:-0} == 1 ]]; then
  fuzz=(-DPLACECOVER_FUZZ=ON)
  # ccache hashes the flags, not the coverage ignorelist's content (as in scripts/fuzz.sh).
  export CCACHE_EXTRAFILES=$root/fuzz/coverage_ignorelist.txt${CCACHE_EXTRAFILES:+:$CCACHE_EXTRAFILES}
fi

t0=$(date +%s)
mkdir -p "$build"
cmake -S . -B "$build" -G Ninja "${launcher[@]}" "${fuzz[@]}" \
  -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 $debug -DNDEBUG" -DCMAKE_CXX_FLAGS="$extra" \
  -DPLACECOVER_SANITIZE=address,undefined \
  -DPLACECOVER_WERROR=OFF \
  -DPLACECOVER_BUILD_TESTS=ON -DPLACECOVER_BUILD_BENCH=OFF -DPLACECOVER_BUILD_PYTHON=OFF \
  >"$build/configure.log" 2>&1 || { cat "$build/configure.log" >&2; exit 1; }
t1=$(date +%s)
echo "sanitize.sh: building ${targets[*]} in $build (-j$jobs)"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
t2=$(date +%s)

status=0
for d in "${dirs[@]}"; do
  [[ -d $build/tests/$d ]] || continue
  ctest --test-dir "$build/tests/$d" --output-on-failure -j "$jobs" --timeout 900 || status=1
done
t3=$(date +%s)
echo "sanitize.sh: configure $((t1 - t0)) s, build $((t2 - t1)) s, tests $((t3 - t2)) s;" \
  "$([[ $status -eq 0 ]] && echo "no sanitizer report, every test passed" || echo FAILED)"
exit "$status"
