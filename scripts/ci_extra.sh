#!/usr/bin/env bash
# The CI's hardening step, after scripts/test.sh: the unit tests under ASan + UBSan
# (scripts/sanitize.sh) and every fuzz harness for FUZZ_SECONDS (default 30) each
# (scripts/fuzz.sh). Fails when either finds anything. Both share one build folder (build-asan:
# the libraries are compiled once, with the sanitizers and libFuzzer's coverage instrumentation)
# and use ccache, so with a warm cache the builds are relinks (docs/benchmarks.md, "Fuzzing", has
# the measured times).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-30}
# A fixed libFuzzer seed: every CI run explores the same inputs (longer, random campaigns:
# scripts/fuzz.sh SECONDS).
export FUZZ_SEED=${FUZZ_SEED:-1}
# From the seeds only, as on CI's fresh machine (a local run ignores the kept corpus).
export FUZZ_FRESH_CORPUS=${FUZZ_FRESH_CORPUS:-1}
status=0
start=$(date +%s)
build=${SANITIZE_BUILD_DIR:-build-asan}
SANITIZE_BUILD_DIR=$build SANITIZE_FUZZ=1 scripts/sanitize.sh || status=1
mid=$(date +%s)
# Two harnesses at a time on a machine with two or more cores (each uses one).
FUZZ_BUILD_DIR=$build FUZZ_CONFIGURED=1 FUZZ_PARALLEL=${FUZZ_PARALLEL:-$(($(nproc) >= 2 ? 2 : 1))} \
  scripts/fuzz.sh "$seconds" || status=1
end=$(date +%s)
echo "ci_extra.sh: sanitizer step $((mid - start)) s, fuzz step $((end - mid)) s" \
  "($([[ $status -eq 0 ]] && echo "no findings" || echo FAILED))"
exit "$status"
