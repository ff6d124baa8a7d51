#!/usr/bin/env bash
# Builds whip with AddressSanitizer and UndefinedBehaviorSanitizer
# (-fsanitize=address,undefined -fno-sanitize-recover=all) in its own build
# folder (build-asan), and runs the whole ctest suite there (the bad-input
# script cli_bad_input is one of its tests), less the cases labelled `slow`
# (the 600-evaluation resume: too slow under the sanitizers for CI's budget;
# the Release run covers it). .ci/run runs it after the Release tests.
#   - The compiler is clang, at -O1 with line tables: it builds this project
#     about twice as fast as gcc under the sanitizers, which keeps .ci/run
#     inside its budget (.ci/run: 90 minutes at most on 2 cores, 60 the aim). The same folder builds the libFuzzer
#     targets (scripts/fuzz.sh then only runs them).
#   - LeakSanitizer suppressions for third-party leaks: scripts/lsan.supp, each
#     with its reason. The project's own leaks are fixed, not suppressed.
#   - Catch2 v2's test-registry teardown frees with a mismatched deallocator
#     after every test has passed; the Catch2 binaries get
#     ASAN_OPTIONS=alloc_dealloc_mismatch=0 (set per test by CMake when
#     WHIP_SANITIZE is on), every other test runs with the full checks.
#   - The allocation-counting test replaces malloc, which ASan owns: it is off
#     in this build (it says so) and runs in the plain build.
#   - The Python module is not built here: an instrumented extension module
#     needs the sanitizer runtime preloaded into python, and clang links that
#     runtime statically into executables. Its pytest suite runs in the Release
#     build (label python).
#   - Label slow here also covers the CLI scripts golden_outputs,
#     cli_optimize_resume, cli_sweep, cli_interrupt, cli_landscape_resume and
#     cli_determinism (4 to 8 minutes each at load 5
#     under the sanitizers; tests/CMakeLists.txt), and two Catch2 cases are
#     skipped by name for the same reason (3.5 and 1.5 minutes): the 1 s
#     direction-vs-hinge2 chain at h = 1e-5 and the table 6.1 fit sweep.
#   - The MPI ranks of cli_sweep_mpi run without the leak check: OpenMPI
#     unloads its components at MPI_Finalize, so their frames cannot be named.
# Environment: WHIP_ASAN_BUILD_DIR (default build-asan), WHIP_JOBS (default nproc).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${WHIP_ASAN_BUILD_DIR:-build-asan}"
jobs="${WHIP_JOBS:-$(nproc)}"
read -r -a extra <<< "${WHIP_CMAKE_ARGS:-}"
source scripts/compiler-cache.sh
mkdir -p "$build_dir"
start=$SECONDS
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
  -DWHIP_SANITIZE=ON -DWHIP_BUILD_FUZZER=ON -DWHIP_BUILD_BENCH=OFF -DWHIP_BUILD_PYTHON=OFF \
  "${compiler_cache[@]}" "${extra[@]}" > "$build_dir/configure.log" 2>&1 || {
  cat "$build_dir/configure.log" >&2
  exit 1
}
grep -E '^(-- MuJoCo|CMake Warning|-- .*not (built|used|found))' "$build_dir/configure.log" || true
# The build runs the Catch2 binaries to list their tests (catch_discover_tests):
# that listing is Catch2's too, so it gets the same option.
ASAN_OPTIONS=alloc_dealloc_mismatch=0 cmake --build "$build_dir" -j"$jobs"
echo "sanitizers: built in $((SECONDS - start)) s"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
tests_start=$SECONDS
ctest --test-dir "$build_dir" --output-on-failure -j"$jobs" -LE slow \
  -E '^(direction chain = hinge2 chain: tips agree|fit: k and b of table 6.1 from the lowest mode)'
echo "sanitizers: the suite (less label slow) ran in $((SECONDS - tests_start)) s; $((SECONDS - start)) s in all"
