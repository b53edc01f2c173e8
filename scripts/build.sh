#!/usr/bin/env bash
# Configures and builds into build/ (or $BUILD_DIR). Extra arguments, and $HANDOVER_CMAKE_ARGS,
# go to CMake's configure step (e.g. HANDOVER_CMAKE_ARGS=-DHANDOVER_SANITIZE=ON).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
generator=()
[ -f "$build_dir/CMakeCache.txt" ] || generator=(-G Ninja)
# shellcheck disable=SC2086  # word splitting of the extra arguments is intended
cmake -S "$root" -B "$build_dir" "${generator[@]}" ${HANDOVER_CMAKE_ARGS:-} "$@"
cmake --build "$build_dir" --parallel "$(nproc)"
