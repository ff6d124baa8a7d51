#!/usr/bin/env bash
# The global-search comparison (issue 36, docs/performance.md "Global search"):
# NLopt DIRECT-L (deterministic: one run) against the batch-parallel searches
# (cmaes, pso, gaco with a population of 20: WHIP_SEEDS seeds each, default 5) on the 7 tasks, the same
# evaluation budget for every method of a task: WHIP_EVALS (planar, default
# 400) and WHIP_SPATIAL_EVALS (spatial, default 100). The batch runs use
# WHIP_THREADS threads (default 2; their points do not depend on it).
# One run at a time -> WHIP_OUT (default out/compare-global)/<task>/<method>_s<seed>/;
# a finished run (run.json) is skipped and a killed one resumed, so the script
# can be started again. scripts/compare-global.py makes the table and the figure.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
whip="${WHIP_BUILD_DIR:-build}/whip"
root="${WHIP_OUT:-out/compare-global}"
threads="${WHIP_THREADS:-2}"
for t in ${WHIP_TASKS:-short medium long fitted t1 t2 t3}; do
  case $t in
    t1|t2|t3) task=(--task spatial --whip fitted --target-index "${t#t}") evals="${WHIP_SPATIAL_EVALS:-100}" ;;
    short|medium|long|fitted) task=(--task planar --whip "$t") evals="${WHIP_EVALS:-400}" ;;
    *) echo "WHIP_TASKS: unknown task '$t': expected short, medium, long, fitted, t1, t2 or t3" >&2; exit 2 ;;
  esac
  for method in ${WHIP_METHODS:-direct-l cmaes pso gaco}; do
    seeds=$(seq 0 $(( ${WHIP_SEEDS:-5} - 1 )))
    parallel=(--threads "$threads")
    [ "$method" = direct-l ] && { seeds=0; parallel=(); }
    [ "$method" = gaco ] && parallel+=(--population 20)  # its default 63 is most of a spatial budget
    for seed in $seeds; do
      out="$root/$t/${method}_s$seed"
      [ -f "$out/run.json" ] && continue
      mkdir -p "$out"
      resume=()
      [ -f "$out/evaluations.csv" ] && resume=(--resume)
      "$whip" optimize "${task[@]}" --algorithm "$method" --seed "$seed" "${parallel[@]}" --evals "$evals" \
        --out "$out" "${resume[@]}" --quiet --json > "$out/run.json.tmp"
      mv "$out/run.json.tmp" "$out/run.json"
      echo "$out: $(date -u +%H:%M:%S) $(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["L_star"], j["evaluations"], j["wall_s"])' "$out/run.json")"
    done
  done
done
