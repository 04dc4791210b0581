#!/usr/bin/env bash
# clang-format check and clang-tidy (the repo's .clang-tidy) over the C++ sources, or over the
# files given as arguments. Needs a configured build (compile_commands.json) in ${BUILD_DIR:-build}.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
if [ $# -gt 0 ]; then files=("$@"); else mapfile -t files < <(git ls-files 'src/*.cpp' 'apps/*.cpp'); fi
clang-format --dry-run -Werror "${files[@]}"
clang-tidy -p "$BUILD_DIR" --quiet "${files[@]}"
