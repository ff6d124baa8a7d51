#!/usr/bin/env bash
# Configures and builds whip (Release) in build/. WHIP_JOBS overrides the
# number of parallel jobs (default: nproc); WHIP_BUILD_DIR the build folder.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${WHIP_BUILD_DIR:-build}"
jobs="${WHIP_JOBS:-$(nproc)}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$jobs"
