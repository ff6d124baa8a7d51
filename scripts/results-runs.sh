#!/usr/bin/env bash
# The equal-budget searches behind docs/results.md: for each task x movement
# family, the same search from scratch (a global DIRECT-L run, then a BOBYQA
# polish from its best distinct point(s)), one run at a time, one thread each,
# task by task. Every run writes OUT/<task>_<family>/{evaluations.csv (with the
# phase of each evaluation), best.json, run.json}; a killed run (no run.json)
# is continued with `whip optimize --resume` when the script is started again,
# a finished one is skipped. Then:
#   scripts/results-equal-budget.py   # OUT/*/run.json -> data/movements/equal_budget.json + the docs/results.md table
#   scripts/results-collect.py OUT/*  # any cell that beats data/movements/best_known.json replaces it
#   build/whip results --half-step --markdown docs/results.md
# Run it in the background so that a closed shell loses nothing:
#   nohup scripts/results-runs.sh > out/results-runs.log 2>&1 &
#   WHIP_FAMILIES        families (default "single two oscillation")
#   WHIP_TASKS           tasks (default "short medium long fitted t1 t2 t3")
#   WHIP_EVALS           global evaluations, planar tasks (default 600)
#   WHIP_POLISH          polish evaluations, planar tasks (default 300)
#   WHIP_SPATIAL_EVALS   global evaluations, spatial tasks (default 400)
#   WHIP_SPATIAL_POLISH  polish evaluations, spatial tasks (default 200)
#   WHIP_STARTS          polish starts (default 1)
#   WHIP_OUT             output folder (default out/results-equal)
#   WHIP_BUILD_DIR       build folder (default build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
whip="${WHIP_BUILD_DIR:-build}/whip"
starts="${WHIP_STARTS:-1}"
root="${WHIP_OUT:-out/results-equal}"
for t in ${WHIP_TASKS:-short medium long fitted t1 t2 t3}; do
  case $t in
    t1|t2|t3) task=(--task spatial --whip fitted --target-index "${t#t}")
              evals="${WHIP_SPATIAL_EVALS:-400}" polish="${WHIP_SPATIAL_POLISH:-200}" ;;
    short|medium|long|fitted) task=(--task planar --whip "$t") evals="${WHIP_EVALS:-600}" polish="${WHIP_POLISH:-300}" ;;
    *) echo "WHIP_TASKS: unknown task '$t': expected short, medium, long, fitted, t1, t2 or t3" >&2; exit 2 ;;
  esac
  for family in ${WHIP_FAMILIES:-single two oscillation}; do
    out="$root/${t}_${family}"
    [ -f "$out/run.json" ] && { echo "$out done"; continue; }
    mkdir -p "$out"
    resume=()
    [ -f "$out/evaluations.csv" ] && resume=(--resume)
    echo "$out: $(date -u +%H:%M:%S) ${resume[*]} $evals + $polish"
    "$whip" optimize "${task[@]}" --movement "$family" --evals "$evals" --polish bobyqa --polish-evals "$polish" \
      --polish-starts "$starts" --out "$out" "${resume[@]}" --quiet --json > "$out/run.json.tmp"
    mv "$out/run.json.tmp" "$out/run.json"
    echo "$out: $(date -u +%H:%M:%S) $(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["L_star"], j["evaluations"], j["wall_s"])' "$out/run.json")"
  done
done
