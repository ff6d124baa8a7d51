#!/usr/bin/env bash
# Builds whip with AddressSanitizer and UndefinedBehaviorSanitizer
# (-fsanitize=address,undefined -fno-sanitize-recover=all) in its own build
# folder (build-asan) and runs the whole ctest suite there, less the cases
# labelled `slow` (too slow under the sanitizers for CI's budget; the Release
# run covers them).
#   - LeakSanitizer suppressions for third-party leaks: scripts/lsan.supp, each
#     with its reason. The project's own leaks are fixed, not suppressed.
#   - Catch2 v2's test-registry teardown frees with a mismatched deallocator
#     after every test has passed; the Catch2 binaries get
#     ASAN_OPTIONS=alloc_dealloc_mismatch=0 (set per test by CMake when
#     WHIP_SANITIZE is on), every other test runs with the full checks.
#   - The allocation-counting test replaces malloc, which ASan owns: it is off
#     in this build (it says so) and runs in the plain build.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${WHIP_ASAN_BUILD_DIR:-build-asan}"
mkdir -p "$build_dir"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWHIP_SANITIZE=ON -DWHIP_BUILD_BENCH=OFF \
  ${WHIP_CMAKE_ARGS:-} > "$build_dir/configure.log" 2>&1 || {
  cat "$build_dir/configure.log" >&2
  exit 1
}
# The build runs the Catch2 binaries to list their tests (catch_discover_tests):
# that listing is Catch2's too, so it gets the same option.
ASAN_OPTIONS=alloc_dealloc_mismatch=0 cmake --build "$build_dir" -j"${WHIP_JOBS:-$(nproc)}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build_dir" --output-on-failure -LE slow
