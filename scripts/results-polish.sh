#!/usr/bin/env bash
# A local polish from a given point (e.g. a documented DIRECT-L optimum):
#   scripts/results-polish.sh NAME FAMILY EVALS X0 [whip task options...]
# writes out/results/NAME_FAMILY/{evaluations.csv, best.json, run.json} like
# scripts/results-runs.sh (BOBYQA; WHIP_POLISH_ALG to change it).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
whip="${WHIP_BUILD_DIR:-build}/whip"
name=$1 family=$2 evals=$3 x0=$4
shift 4
out="out/results/${name}_${family}"
mkdir -p "$out"
"$whip" optimize "$@" --movement "$family" --algorithm "${WHIP_POLISH_ALG:-bobyqa}" --evals "$evals" --x0="$x0" \
  --out "$out" --quiet --json > "$out/run.json.tmp"
mv "$out/run.json.tmp" "$out/run.json"
echo "$out: $(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["L_star"], j["evaluations"])' "$out/run.json")"
