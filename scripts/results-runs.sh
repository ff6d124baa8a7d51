#!/usr/bin/env bash
# The searches behind docs/results.md: for each task x movement family, a
# global DIRECT-L run and a BOBYQA polish from its best distinct points, one
# run at a time (one thread each). Every run writes out/results/<task>_<family>/
# {evaluations.csv (with the phase of each evaluation), best.json, run.json}.
# Then `build/whip results --half-step --markdown docs/results.md` after the
# best points are copied into data/movements/best_known.json
# (scripts/results-collect.py does that).
#   WHIP_FAMILIES  families (default "single two oscillation")
#   WHIP_TASKS     tasks (default "short medium long fitted t1 t2 t3")
#   WHIP_EVALS     global evaluations (default 600)
#   WHIP_POLISH    polish evaluations (default 300)
#   WHIP_STARTS    polish starts (default 1)
#   WHIP_BUILD_DIR build folder (default build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
whip="${WHIP_BUILD_DIR:-build}/whip"
evals="${WHIP_EVALS:-600}"
polish="${WHIP_POLISH:-300}"
starts="${WHIP_STARTS:-1}"
for family in ${WHIP_FAMILIES:-single two oscillation}; do
  for t in ${WHIP_TASKS:-short medium long fitted t1 t2 t3}; do
    case $t in
      t1|t2|t3) task=(--task spatial --whip fitted --target-index "${t#t}") ;;
      *) task=(--task planar --whip "$t") ;;
    esac
    out="out/results/${t}_${family}"
    [ -f "$out/run.json" ] && { echo "$out done"; continue; }
    mkdir -p "$out"
    "$whip" optimize "${task[@]}" --movement "$family" --evals "$evals" --polish bobyqa --polish-evals "$polish" \
      --polish-starts "$starts" --out "$out" --quiet --json > "$out/run.json.tmp"
    mv "$out/run.json.tmp" "$out/run.json"
    echo "$out: $(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["L_star"], j["evaluations"])' "$out/run.json")"
  done
done
