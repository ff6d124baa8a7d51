#!/usr/bin/env bash
# Fuzzes the JSON model-file parser with libFuzzer for WHIP_FUZZ_SECONDS
# (default 60) seconds, starting from tests/fuzz/corpus, in its own build
# folder (build-fuzz, clang with address and undefined-behaviour sanitizers).
# A crash fails the script and prints the crashing input in base64, to be added
# to tests/fuzz/corpus as a regression case. Needs clang and libclang-rt-14-dev
# (libFuzzer's runtime), which scripts/install-deps.sh installs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir="${WHIP_FUZZ_BUILD_DIR:-build-fuzz}"
seconds="${WHIP_FUZZ_SECONDS:-60}"
CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWHIP_BUILD_FUZZER=ON \
  -DWHIP_BUILD_TESTS=OFF -DWHIP_BUILD_BENCH=OFF -DWHIP_WITH_MUJOCO=OFF > "$build_dir.configure.log" 2>&1 || {
  cat "$build_dir.configure.log" >&2
  exit 1
}
cmake --build "$build_dir" -j"${WHIP_JOBS:-$(nproc)}" --target whip_fuzz_model_json

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp tests/fuzz/corpus/* "$work/"
mkdir -p "$work/artifacts"
log="$build_dir/fuzz.log"
if "$build_dir/whip_fuzz_model_json" "$work" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$work/artifacts/" > "$log" 2>&1; then
  stats=$(grep -E '^#[0-9]+.*(DONE|pulse)' "$log" | tail -n 1 || true)
  echo "fuzz: no crash in ${seconds} s: ${stats}"
  echo "fuzz: corpus $(ls tests/fuzz/corpus | wc -l) seed files, $(ls "$work" | grep -vc artifacts) after the run"
else
  tail -n 40 "$log" >&2
  for f in "$work"/artifacts/*; do
    [ -f "$f" ] || continue
    echo "fuzz: crashing input $(basename "$f") (base64):" >&2
    base64 -w0 "$f" >&2
    echo >&2
  done
  exit 1
fi
