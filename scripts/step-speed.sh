#!/usr/bin/env bash
# The controlled step's speed, in one command (issue 35): on a quiet machine,
#   scripts/step-speed.sh [BUILD_DIR]        (default build/, configured with MuJoCo)
# prints the load, `whip bench --json`'s controlled-step rows by both methods
# (one process, engines alternating; each engine in its own process) and the
# ratios to the 6-D baseline ABA (whip_step_ratio measure), as one JSON object
# per line, and a summary table. docs/performance.md says how to read it.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${1:-build}"
for exe in "$build/whip" "$build/whip_step_ratio"; do
  [ -x "$exe" ] || { echo "step-speed: $exe not found: expected a built tree (scripts/build.sh)" >&2; exit 2; }
done
echo "load: $(uptime)"
bench=$("$build/whip" bench --json --quiet --node-counts 25 --repeats "${WHIP_REPEATS:-31}" --steps 1000)
ratio=$("$build/whip_step_ratio" measure "${WHIP_REPEATS:-31}")
echo "$bench"
echo "$ratio" | python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)))'
python3 - "$bench" "$ratio" <<'PY'
import json, sys
b, r = json.loads(sys.argv[1]), json.loads(sys.argv[2])
sep = b.get("controlled_step_separate_process") or {}
print("| model | whip us (1 process) | MuJoCo us (1 process) | speed-up (1 process) | speed-up (separate) | ratio to 6-D ABA |")
print("|---|---|---|---|---|---|")
for row, kind in zip(b["controlled_step"], ["planar", "spatial"]):
    s = sep.get(kind, {})
    f = lambda x: "n/a" if x is None else f"{x:.2f}"
    print(f"| {kind} | {f(row['step_us_ours'])} | {f(row['step_us_mujoco'])} | {f(row['speedup'])} | "
          f"{f(s.get('speedup'))} | {r[kind]['ratio']:.3f} |")
PY
