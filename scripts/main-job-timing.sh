#!/usr/bin/env bash
# The main job's acceptance (issue 36, docs/performance.md "The main job"): the
# wall time of ./scripts/run-default.sh, everything included (the install and
# build checks, the optimisation, the evaluation, the plots, the GIF and the
# viewer), against that of the thesis's reproduction alone,
#   whip optimize --task planar --whip fitted --algorithm direct-l --evals 600,
# measured in turn on the same machine, WHIP_REPEATS times (default 1), each
# from scratch (no --resume replay). Prints each wall time, the ratio, both L*
# and the load average (the 1-minute one before and after each command).
# Builds `whip` first (not timed). Output under WHIP_OUT (default out/main-job-timing).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root="${WHIP_OUT:-out/main-job-timing}"
whip="${WHIP_BUILD_DIR:-build}/whip"
./scripts/build.sh whip > /dev/null
mkdir -p "$root"
load() { cut -d' ' -f1 /proc/loadavg; }
seconds() { date +%s.%N; }
lstar() { /usr/bin/python3 -c 'import json,sys; print("%.6f" % json.load(open(sys.argv[1]))["L_star"])' "$1"; }
for k in $(seq 1 "${WHIP_REPEATS:-1}"); do
  rm -rf "$root/direct-l" "$root/main"
  l0=$(load) t0=$(seconds)
  "$whip" optimize --task planar --whip fitted --algorithm direct-l --evals 600 --out "$root/direct-l" --quiet --json \
    > "$root/direct-l.json"
  t1=$(seconds) l1=$(load)
  WHIP_OUT="$root/main" ./scripts/run-default.sh > "$root/main.log" 2>&1
  t2=$(seconds) l2=$(load)
  /usr/bin/python3 - "$t0" "$t1" "$t2" "$l0" "$l1" "$l2" "$(lstar "$root/direct-l.json")" \
    "$(lstar "$root/main/evaluate.json")" "$k" <<'PY'
import sys
t0, t1, t2, l0, l1, l2 = map(float, sys.argv[1:7])
base, main = t1 - t0, t2 - t1
print(f"run {sys.argv[9]}: direct-l 600 alone {base:.1f} s (L* {sys.argv[7]} m, load {l0:.1f} -> {l1:.1f}); "
      f"run-default.sh {main:.1f} s (L* {sys.argv[8]} m, load {l1:.1f} -> {l2:.1f}); ratio {main / base:.2f}")
PY
done
