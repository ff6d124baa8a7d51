#!/bin/sh
# Determinism (issue 23, item 8): the same inputs give the same bytes in every
# result file, timing columns and provenance lines (date, command line) apart:
#   - simulate's CSV and evaluate's trajectory CSV, two runs;
#   - optimize's evaluations.csv (less its wall_s column) and best.json (less
#     its provenance), two runs;
#   - landscape's CSV with 1, 2 and 3 threads;
#   - the sweep's table with 1, 2 and 3 threads is cli_sweep.sh's.
# Usage: cli_determinism.sh WHIP
set -u
whip=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# strip FILE: the file less its '#' provenance lines.
strip() { grep -v '^#' "$1"; }
same() {  # same WHAT A B
  strip "$2" >"$dir/a" && strip "$3" >"$dir/b" && cmp -s "$dir/a" "$dir/b" || fail "$1: $2 and $3 differ"
}

for k in 1 2; do
  "$whip" simulate --whip short --duration 0.5 --out "$dir/sim$k.csv" >/dev/null || fail "simulate: exit $?"
  "$whip" evaluate --task planar --whip fitted --params=-1.367,0.015,1.571,0.054,0.810 --duration 1.5 \
    --out "$dir/traj$k.csv" >/dev/null || fail "evaluate: exit $?"
  "$whip" optimize --task planar --whip fitted --quiet --evals 40 --out "$dir/opt$k" >/dev/null || fail "optimize: exit $?"
done
same "simulate, two runs" "$dir/sim1.csv" "$dir/sim2.csv"
same "evaluate --out, two runs" "$dir/traj1.csv" "$dir/traj2.csv"
# evaluations.csv without the wall_s column (found by name in the header).
for k in 1 2; do
  strip "$dir/opt$k/evaluations.csv" | awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s") w = i }
    { out = ""; for (i = 1; i <= NF; i++) if (i != w) out = out (out == "" ? "" : ",") $i; print out }' \
    >"$dir/evals$k.csv"
done
cmp -s "$dir/evals1.csv" "$dir/evals2.csv" || fail "optimize, two runs: evaluations.csv differs (wall_s apart)"
python3 -c 'import json,sys
a,b=(json.load(open(f)) for f in sys.argv[1:3])
for d in (a,b): d.pop("provenance")
sys.exit(0 if a==b else 1)' "$dir/opt1/best.json" "$dir/opt2/best.json" || fail "optimize, two runs: best.json differs"

for t in 1 2 3; do
  "$whip" landscape --task planar --whip fitted --duration 1.6 --around=-1.367,0.015,1.571,0.054,0.810 --vary phi_1f,D \
    --half-width 0.02 --step 0.005 --threads $t --quiet --out "$dir/land$t.csv" >/dev/null || fail "landscape --threads $t: exit $?"
done
same "landscape, 1 and 2 threads" "$dir/land1.csv" "$dir/land2.csv"
same "landscape, 1 and 3 threads" "$dir/land1.csv" "$dir/land3.csv"
echo "ok: simulate, evaluate, optimize (two runs) and landscape (1, 2, 3 threads) give the same bytes, timings and provenance apart"
