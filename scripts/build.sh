#!/usr/bin/env bash
# Configures and builds whip (Release) in build/. Arguments name the targets to
# build (default: all of them, i.e. the tests and benchmarks too).
#   WHIP_JOBS        parallel jobs (default: nproc)
#   WHIP_BUILD_DIR   build folder (default: build)
#   WHIP_CMAKE_ARGS  extra configure arguments, e.g. "-DWHIP_WITH_MUJOCO=ON"
#   WHIP_CCACHE      0: compile without ccache (default: through it when installed)
# The configure step only runs when its arguments change (or the folder is new),
# so a later call with other targets reuses every object already built.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${WHIP_BUILD_DIR:-build}"
jobs="${WHIP_JOBS:-$(nproc)}"
read -r -a extra <<< "${WHIP_CMAKE_ARGS:-}"
source scripts/compiler-cache.sh
mkdir -p "$build_dir"
configure=(-S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${compiler_cache[@]}" "${extra[@]}")
# A build folder configured with the same arguments is not configured again:
# `cmake --build` re-runs the configure step itself when a CMakeLists.txt changed.
stamp="$build_dir/configure.args"
if [ ! -f "$build_dir/CMakeCache.txt" ] || [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "${configure[*]}" ]; then
  rm -f "$stamp"
  cmake "${configure[@]}" > "$build_dir/configure.log" 2>&1 || {
    cat "$build_dir/configure.log" >&2
    exit 1
  }
  printf '%s' "${configure[*]}" > "$stamp"
  grep -E '^(-- MuJoCo|CMake Warning|-- .*not (built|used|found))' "$build_dir/configure.log" || true
fi
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j"$jobs" "${targets[@]}"
