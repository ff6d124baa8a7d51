#!/usr/bin/env bash
# Fuzzes the five parsers of user files with libFuzzer (the JSON and MJCF model
# files, sweep specs, evaluations.csv replay, trajectory CSVs), WHIP_FUZZ_SECONDS
# (default 60) seconds each, starting from tests/fuzz/corpus*, in its own build
# folder (build-fuzz, clang with address and undefined-behaviour sanitizers).
# A crash fails the script and prints the crashing input in base64, to be added
# to tests/fuzz/corpus as a regression case. Needs clang and libclang-rt-14-dev
# (libFuzzer's runtime), which scripts/install-deps.sh installs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${WHIP_FUZZ_BUILD_DIR:-build-fuzz}"
seconds="${WHIP_FUZZ_SECONDS:-60}"
# A folder that scripts/test-sanitizers.sh configured (WHIP_BUILD_FUZZER=ON) is
# reused as it is; any other is configured for the fuzzers alone.
if ! grep -qs '^WHIP_BUILD_FUZZER:BOOL=ON' "$build_dir/CMakeCache.txt"; then
  CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWHIP_BUILD_FUZZER=ON \
    -DWHIP_BUILD_TESTS=OFF -DWHIP_BUILD_BENCH=OFF -DWHIP_BUILD_PYTHON=OFF -DWHIP_WITH_MUJOCO=OFF \
    > "$build_dir.configure.log" 2>&1 || {
    cat "$build_dir.configure.log" >&2
    exit 1
  }
fi
targets="model_json model_mjcf sweep_spec evaluations_csv trajectory_csv"
cmake --build "$build_dir" -j"${WHIP_JOBS:-$(nproc)}" --target $(for t in $targets; do printf 'whip_fuzz_%s ' "$t"; done)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
# fuzz FORMAT SEEDS: WHIP_FUZZ_SECONDS each.
fuzz() {
  local format=$1 seeds=$2 corpus="$work/$1" log="$build_dir/fuzz_$1.log"
  mkdir -p "$corpus" "$work/artifacts_$1"
  cp "$seeds"/* "$corpus/"
  if "$build_dir/whip_fuzz_$format" "$corpus" -max_total_time=$seconds -max_len=4096 -timeout=10 \
      -rss_limit_mb=2048 -artifact_prefix="$work/artifacts_$1/" > "$log" 2>&1; then
    echo "fuzz $format: no crash in $seconds s: $(grep -E '^#[0-9]+' "$log" | tail -n 1)"
    echo "fuzz $format: $(ls "$seeds" | wc -l) seed files, $(ls "$corpus" | wc -l) in the corpus after the run"
  else
    status=1
    tail -n 40 "$log" >&2
    for f in "$work/artifacts_$1"/*; do
      [ -f "$f" ] || continue
      echo "fuzz $format: crashing input $(basename "$f") (base64):" >&2
      base64 -w0 "$f" >&2
      echo >&2
    done
  fi
}
fuzz model_json tests/fuzz/corpus
fuzz model_mjcf tests/fuzz/corpus_mjcf
fuzz sweep_spec tests/fuzz/corpus_sweep
fuzz evaluations_csv tests/fuzz/corpus_evaluations
fuzz trajectory_csv tests/fuzz/corpus_trajectory
exit $status
