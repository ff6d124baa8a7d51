#!/usr/bin/env bash
# Configures and builds whip (Release) in build/. Arguments name the targets to
# build (default: all of them, i.e. the tests and benchmarks too).
#   WHIP_JOBS        parallel jobs (default: nproc)
#   WHIP_BUILD_DIR   build folder (default: build)
#   WHIP_CMAKE_ARGS  extra configure arguments, e.g. "-DWHIP_WITH_MUJOCO=ON"
#   WHIP_CCACHE      0: compile without ccache (default: through it when installed)
# The configure step only re-runs when its arguments change, so a later call
# with other targets reuses every object already built.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${WHIP_BUILD_DIR:-build}"
jobs="${WHIP_JOBS:-$(nproc)}"
read -r -a extra <<< "${WHIP_CMAKE_ARGS:-}"
source scripts/compiler-cache.sh
mkdir -p "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${compiler_cache[@]}" "${extra[@]}" > "$build_dir/configure.log" 2>&1 || {
  cat "$build_dir/configure.log" >&2
  exit 1
}
grep -E '^(-- MuJoCo|CMake Warning|-- .*not (built|used|found))' "$build_dir/configure.log" || true
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j"$jobs" "${targets[@]}"
