#!/usr/bin/env bash
# scripts/fuzz.sh SECONDS [HARNESS...]: builds the libFuzzer harnesses (fuzz/, clang-14 with
# -fsanitize=fuzzer,address,undefined) in build-fuzz, sets up their corpora and runs each
# HARNESS (default: all) for SECONDS. Exits non-zero on any crash, sanitizer report, leak,
# timeout (-timeout=10), out-of-memory (-rss_limit_mb=2048) or exit-3-class exception; the
# inputs are kept in build-fuzz/findings/HARNESS-*. Prints the executions of every harness.
#
#   harnesses: scenario robot urdf mesh map report (fuzz/README.md)
#   FUZZ_BUILD_DIR=DIR     build folder (default build-fuzz)
#   FUZZ_CXX=COMPILER      default clang++-14 (needs libclang-rt-14-dev)
#   FUZZ_JOBS=N            build parallelism (default nproc)
#   FUZZ_CONFIGURED=1      FUZZ_BUILD_DIR is already configured with PLACECOVER_FUZZ=ON (e.g. by
#                          SANITIZE_FUZZ=1 scripts/sanitize.sh): keep its configuration and flags
#                          and only build the harnesses there
#   FUZZ_PARALLEL=N        harnesses run at once (default 1)
#   FUZZ_SEEDS_ONLY=1      build and set up the corpora, run every seed and regression once
#   FUZZ_REGRESSIONS=0     skip fuzz/regressions/ (default: run them first; any failure fails)
#   FUZZ_RUNS=N            stop a harness after N executions too (libFuzzer's -runs; whichever
#                          of SECONDS and N comes first; per worker)
#   FUZZ_WORKERS=N         processes per harness (default 1), sharing its corpus; worker K > 1
#                          logs to logs/fuzz_HARNESS.wK.log and the executions are summed.
#                          FUZZ_PARALLEL x FUZZ_WORKERS processes run at once
#   FUZZ_SEED=N            libFuzzer's -seed (default: random; worker K gets N + K - 1). CI uses
#                          a fixed one; a run is still not repeatable across machines (libFuzzer
#                          reads the seed folders in directory order, which differs between file
#                          systems), nor quite between processes (with address-space randomisation
#                          the coverage of one input differs by a few edges from one process to
#                          the next)
#   FUZZ_FRESH_CORPUS=1    start from the seeds only, as CI does, in a temporary corpus (the kept
#                          corpus in FUZZ_BUILD_DIR/corpus is neither read nor grown)
#   PLACECOVER_CLI=FILE    the placecover CLI that writes the map and solution seeds (default:
#                          build/placecover when it runs, else the one built in FUZZ_BUILD_DIR)
#
# Corpora: FUZZ_BUILD_DIR/corpus/HARNESS (kept between runs, new inputs land there), seeded each
# run from fuzz/corpus/HARNESS (small hand-written inputs), project files (scenarios, robots,
# meshes, report fixtures), the shared models beside the project when present, and files the
# CLI writes at setup (a 2000-sample map, solution.json and summary.json of small_humanoid).
# fuzz/regressions/HARNESS/* (inputs of past findings) run first and must pass.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
all=(scenario robot urdf mesh map report)

usage() { echo "usage: scripts/fuzz.sh SECONDS [${all[*]}]" >&2; exit 2; }
[[ $# -ge 1 && $1 =~ ^[0-9]+$ ]] || usage
seconds=$1
shift
harnesses=("$@")
[[ ${#harnesses[@]} -gt 0 ]] || harnesses=("${all[@]}")
for h in "${harnesses[@]}"; do
  [[ " ${all[*]} " == *" $h "* ]] || { echo "fuzz.sh: unknown harness '$h'" >&2; usage; }
done

build=${FUZZ_BUILD_DIR:-build-fuzz}
mkdir -p "$build"
build=$(cd "$build" && pwd)
cxx=${FUZZ_CXX:-clang++-14}
jobs=${FUZZ_JOBS:-$(nproc)}
parallel=${FUZZ_PARALLEL:-1}
workers=${FUZZ_WORKERS:-1}
[[ $workers =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: FUZZ_WORKERS must be a positive integer" >&2; exit 2; }
findings=$build/findings
mkdir -p "$findings" "$build/logs"

# Per harness: max input length (bytes), dictionary, largest seed taken from project files.
declare -A max_len=([scenario]=8192 [robot]=65536 [urdf]=32768 [mesh]=32768 [map]=65536
                    [report]=65536)
declare -A dict=([scenario]=yaml [robot]=yaml [urdf]=urdf [mesh]=mesh [map]=map [report]=json)

# --- build ------------------------------------------------------------------------------------
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
[[ " ${harnesses[*]} " == *" map "* ]] && targets+=(fuzz_map_seeds)
t0=$(date +%s)
if [[ ${FUZZ_CONFIGURED:-0} == 1 ]]; then
  grep -q '^PLACECOVER_FUZZ:BOOL=ON$' "$build/CMakeCache.txt" 2>/dev/null || {
    echo "fuzz.sh: FUZZ_CONFIGURED=1 but $build is not configured with PLACECOVER_FUZZ=ON" >&2
    exit 2
  }
else
cmake -S . -B "$build" -G Ninja "${launcher[@]}" \
  -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" \
  -DCMAKE_CXX_FLAGS=-Wno-unknown-warning-option \
  -DPLACECOVER_FUZZ=ON -DPLACECOVER_SANITIZE=address,undefined -DPLACECOVER_WERROR=OFF \
  -DPLACECOVER_BUILD_TESTS=OFF -DPLACECOVER_BUILD_BENCH=OFF -DPLACECOVER_BUILD_PYTHON=OFF \
  >"$build/logs/configure.log" 2>&1 || { cat "$build/logs/configure.log" >&2; exit 1; }
fi
# ccache hashes the preprocessed source and the flags, not the coverage ignorelist's content.
export CCACHE_EXTRAFILES=$root/fuzz/coverage_ignorelist.txt${CCACHE_EXTRAFILES:+:$CCACHE_EXTRAFILES}
echo "fuzz.sh: building ${targets[*]} in $build (-j$jobs)"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
t1=$(date +%s)

# --- sanitizer settings (the harnesses, and the CLI when it is the ASan one of this build) -------
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export PLACECOVER_SOURCE_DIR=$root
# Scratch files of the harnesses (inputs that must be files): tmpfs when there is one.
tmp_base=/dev/shm
[[ -d $tmp_base && -w $tmp_base ]] || tmp_base=${TMPDIR:-/tmp}
export PLACECOVER_FUZZ_TMPDIR
PLACECOVER_FUZZ_TMPDIR=$(mktemp -d "$tmp_base/placecover-fuzz.XXXXXX")
trap 'rm -rf "$PLACECOVER_FUZZ_TMPDIR"' EXIT

# --- corpora ----------------------------------------------------------------------------------
seeds=$build/seeds
gen=$build/seeds/generated
mkdir -p "$gen"

cli() {
  if [[ -n ${PLACECOVER_CLI:-} ]]; then
    echo "$PLACECOVER_CLI"
  elif [[ -x build/placecover ]] && build/placecover --help >/dev/null 2>&1; then
    echo "$root/build/placecover"
  else
    cmake --build "$build" -j "$jobs" --target placecover >&2 && echo "$build/placecover"
  fi
}

# Files the CLI writes (kept in seeds/generated; delete it to regenerate).
generate() {
  local need_map=0 need_report=0 exe
  [[ " ${harnesses[*]} " == *" map "* && ! -s $gen/humanoid.pcrm ]] && need_map=1
  [[ " ${harnesses[*]} " == *" report "* && ! -s $gen/eval/summary.json ]] && need_report=1
  [[ $need_map -eq 1 || $need_report -eq 1 ]] || return 0
  exe=$(cli) || { echo "fuzz.sh: warning: no placecover CLI; map/report seeds skipped" >&2; return 0; }
  echo "fuzz.sh: writing seed files with $exe"
  if [[ $need_map -eq 1 ]]; then
    "$exe" reachmap build robots/humanoid/robot.yaml --samples 2000 --resolution 0.2 \
      --out "$gen/humanoid.pcrm" >"$build/logs/seed-map.log" 2>&1 || echo "fuzz.sh: warning: map seed failed (logs/seed-map.log)" >&2
    "$exe" reachmap build robots/manlift/robot.yaml --samples 2000 --resolution 2.0 \
      --directions 8 --out "$gen/manlift.pcrm" >>"$build/logs/seed-map.log" 2>&1 || true
  fi
  if [[ $need_report -eq 1 ]]; then
    "$exe" plan scenarios/small_humanoid/scenario.yaml --out "$gen/plan" \
      >"$build/logs/seed-report.log" 2>&1 || echo "fuzz.sh: warning: plan seed failed (logs/seed-report.log)" >&2
    "$exe" evaluate scenarios/small_humanoid/scenario.yaml --runs 2 --out "$gen/eval" \
      >>"$build/logs/seed-report.log" 2>&1 || echo "fuzz.sh: warning: evaluate seed failed (logs/seed-report.log)" >&2
  fi
}

setup_seeds() {
  local h=$1 dir=$seeds/$1
  rm -rf "$dir"
  mkdir -p "$dir" "$build/corpus/$h"
  if compgen -G "fuzz/corpus/$h/*" >/dev/null; then cp fuzz/corpus/"$h"/* "$dir"/; fi
  case $h in
    scenario)
      for f in scenarios/*/scenario.yaml; do cp "$f" "$dir/$(basename "$(dirname "$f")").yaml"; done ;;
    robot | urdf)
      python3 fuzz/make_seeds.py "$h" "$root" "$dir" --max-bytes 65536 >/dev/null ;;
    mesh)
      python3 fuzz/make_seeds.py mesh "$root" "$dir" --max-bytes 24576 >/dev/null ;;
    map)
      for m in "$gen"/*.pcrm; do
        if [[ -s $m ]]; then "$build/fuzz/fuzz_map_seeds" "$m" "$dir"; fi
      done ;;
    report)
      local extra=()
      for f in "$gen/plan/solution.json" "$gen/eval/summary.json"; do
        if [[ -s $f ]]; then extra+=("$f"); fi
      done
      python3 fuzz/make_seeds.py report "$root" "$dir" "${extra[@]}" >/dev/null ;;
  esac
  echo "$h: $(find "$dir" -type f | wc -l) seeds, $(find "$build/corpus/$h" -type f | wc -l) corpus inputs"
}

generate
for h in "${harnesses[@]}"; do setup_seeds "$h"; done
if [[ -s $gen/eval/run_000/solution.json ]]; then
  export PLACECOVER_FUZZ_REPORT_RUN=$gen/eval/run_000/solution.json
fi
t2=$(date +%s)

# --- runs -------------------------------------------------------------------------------------
# Classifies a finished run from its log: ok, or the kind of finding.
classify() {
  local log=$1 rc=$2
  if [[ $rc -eq 0 ]]; then echo ok; return; fi
  if [[ $rc -eq 124 || $rc -eq 137 ]]; then echo "hang(wall-clock cap)"
  elif [[ $rc -eq 72 ]] && grep -q "libFuzzer: run interrupted" "$log"; then echo "interrupted(signal)"
  elif grep -q "libFuzzer: timeout" "$log"; then echo timeout
  elif grep -q "libFuzzer: out-of-memory\|allocation-size-too-big\|requested allocation size" "$log"; then echo oom
  elif grep -q "LeakSanitizer" "$log"; then echo leak
  elif grep -q "exception of the exit-3 class" "$log"; then echo exit-3-exception
  elif grep -q "contract violated" "$log"; then echo contract
  elif grep -q "runtime error:" "$log"; then echo ubsan
  elif grep -q "ai_assert failure" "$log"; then echo "abort(assimp ai_assert)"
  elif grep -q "AddressSanitizer" "$log"; then echo asan
  else echo "crash(rc=$rc)"; fi
}

run_one() {
  local h=$1 exe=$build/fuzz/fuzz_$1 log=$build/logs/fuzz_$1.log
  local reg_log=$build/logs/fuzz_$1.regressions.log rc=0 reg_rc=0
  local common=(-timeout=10 -rss_limit_mb=2048 -max_len="${max_len[$h]}"
                -dict="$root/fuzz/dict/${dict[$h]}.dict" -artifact_prefix="$findings/$h-"
                -print_final_stats=1 -close_fd_mask=1)
  local corpus=$build/corpus/$h
  if [[ ${FUZZ_FRESH_CORPUS:-0} == 1 ]]; then corpus=$PLACECOVER_FUZZ_TMPDIR/corpus-$h; fi
  mkdir -p "$corpus"
  # A wall-clock cap on top of libFuzzer's own limits: a crash report can hang (the symbolizer
  # forked from a process at its memory limit), and CI must still finish.
  local guard=(timeout -k 30 "$((seconds + 300))")
  : >"$log"
  : >"$reg_log"
  if [[ ${FUZZ_REGRESSIONS:-1} == 1 ]] && compgen -G "fuzz/regressions/$h/*" >/dev/null; then
    # One process per file: each reproducer is reported, not only the first.
    local f
    for f in "$root"/fuzz/regressions/"$h"/*; do
      local one=0
      timeout -k 10 120 "$exe" "${common[@]}" -runs=1 "$f" \
        >"$reg_log.one" 2>&1 || one=$?
      if [[ $one -ne 0 ]]; then
        reg_rc=1
        echo "  regression ${f#"$root"/}: $(classify "$reg_log.one" "$one")" >>"$reg_log"
      fi
    done
    rm -f "$reg_log.one"
  fi
  local logs=("$log") bad_log=$log
  if [[ ${FUZZ_SEEDS_ONLY:-0} == 1 ]]; then
    local seed=()
    if [[ -n ${FUZZ_SEED:-} ]]; then seed=(-seed="$FUZZ_SEED"); fi
    "${guard[@]}" "$exe" "${common[@]}" "${seed[@]}" -runs=0 \
      "$corpus" "$seeds/$h" >>"$log" 2>&1 || rc=$?
  else
    local limits=(-max_total_time="$seconds")
    if [[ -n ${FUZZ_RUNS:-} ]]; then limits+=(-runs="$FUZZ_RUNS"); fi
    local k pids=()
    for ((k = 1; k <= workers; k++)); do
      local wlog=$log seed=()
      if [[ $k -gt 1 ]]; then
        wlog=$build/logs/fuzz_$h.w$k.log
        : >"$wlog"
        logs+=("$wlog")
      fi
      if [[ -n ${FUZZ_SEED:-} ]]; then seed=(-seed="$((FUZZ_SEED + k - 1))"); fi
      "${guard[@]}" "$exe" "${common[@]}" "${seed[@]}" "${limits[@]}" "$corpus" "$seeds/$h" \
        >>"$wlog" 2>&1 &
      pids+=($!)
    done
    for ((k = 0; k < workers; k++)); do
      local one=0
      wait "${pids[k]}" || one=$?
      if [[ $one -ne 0 && $rc -eq 0 ]]; then rc=$one bad_log=${logs[k]}; fi
    done
  fi
  local execs speed result
  execs=$(awk '/^stat::number_of_executed_units:/ {s += $2} END {print s + 0}' "${logs[@]}")
  speed=$(awk '/^stat::average_exec_per_sec:/ {v[FILENAME] = $2}
               END {for (f in v) s += v[f]; print s + 0}' "${logs[@]}")
  result=$(classify "$bad_log" "$rc")
  local note=""
  [[ $workers -eq 1 ]] || note=" ($workers workers)"
  [[ $reg_rc -eq 0 ]] || result="$result; regressions FAIL"
  {
    printf '%-9s %12s execs %8s exec/s %6s corpus%s  %s\n' "$h" "$execs" "$speed" \
      "$(find "$corpus" -type f | wc -l)" "$note" "$result"
    cat "$reg_log"
  } >"$build/logs/fuzz_$h.result"
}

for h in "${harnesses[@]}"; do
  rm -f "$build/logs/fuzz_$h.result"
  run_one "$h" &
  while [[ $(jobs -rp | wc -l) -ge $parallel ]]; do wait -n || true; done
done
wait || true
t3=$(date +%s)

status=0

echo "fuzz.sh: build $((t1 - t0)) s, corpus setup $((t2 - t1)) s, fuzzing $((t3 - t2)) s" \
  "(${seconds} s per harness)"
for h in "${harnesses[@]}"; do
  [[ -s $build/logs/fuzz_$h.result ]] || echo "$h: no result (see $build/logs/fuzz_$h.log)" \
    >"$build/logs/fuzz_$h.result"
  cat "$build/logs/fuzz_$h.result"
  if ! head -1 "$build/logs/fuzz_$h.result" | grep -q ' ok$'; then
    status=1
    echo "  log: $build/logs/fuzz_$h.log"
    grep -h -m3 -E "ERROR:|runtime error:|exception of the exit-3|contract violated|Test unit written" \
      "$build/logs/fuzz_$h.log" | sed 's/^/  /' || true
  fi
done
exit "$status"
