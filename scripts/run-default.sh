#!/usr/bin/env bash
# Fresh Debian 12 machine to the flagship result: installs what is missing,
# builds, and runs the main job: the planar whip-targeting optimisation of the
# fitted whip (thesis ch. 7), 600 DIRECT-L evaluations polished by 120 BOBYQA ones, with its live progress
# line, result, convergence plot, a time-lapse, a movie (movie.gif) and the browser viewer (movie.html) of the best movement.
# WHIP_OUT overrides the output folder (default out/fitted).
# A rerun never loses the first run's results: the optimisation runs with
# --resume, so a finished run with the same settings is replayed from its
# evaluations.csv at once (a resume with nothing left to do), one interrupted
# with Ctrl-C continues where it stopped, and a run of other settings in the
# folder is refused with a message naming the setting. The evaluation, the
# plots and the movie are then remade from best.json.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

./scripts/install-deps.sh
./scripts/build.sh whip  # only what the main job needs; test.sh builds the rest
whip="${WHIP_BUILD_DIR:-build}/whip"
out="${WHIP_OUT:-out/fitted}"
python=/usr/bin/python3
[ -x "$python" ] || python=python3

# The search: the thesis's reproduction (DIRECT-L, 600 evaluations: L* 0.015947 m), then BOBYQA from its
# best point, 120 evaluations (L* 0.013647 m; docs/performance.md "The main job" says why not a parallel search).
"$whip" optimize --task planar --whip fitted --algorithm direct-l --evals 600 --polish bobyqa --polish-evals 120 \
  --out "$out" --resume
params=$("$python" -c 'import json,sys; print(",".join(repr(x) for x in json.load(open(sys.argv[1]))["params"]))' "$out/best.json")
# The convergence on a log L axis (0.045 -> 0.014 m is the improvement that matters), titled with task and whip,
# drawn while the best movement is evaluated; then the time-lapse (titled with the exact L* and t* of
# evaluate.json, not the 200 Hz samples'), the GIF and the viewer at once, one core each as they come.
"$python" apps/plots/plot_convergence.py "$out" --log --out "$out/convergence.png" & convergence=$!
"$whip" evaluate --task planar --whip fitted --params="$params" --out "$out/trajectory.csv" --sample-rate 200 \
  --json > "$out/evaluate.json"
"$python" -c 'import json,sys; r=json.load(open(sys.argv[1])); print("L* = %.6f m at t* = %.4f s" % (r["L_star"], r["t_star"]))' "$out/evaluate.json"
"$python" apps/plots/plot_timelapse.py "$out/trajectory.csv" --result "$out/evaluate.json" --out "$out/timelapse.png" &
timelapse=$!
"$whip" animate "$out/trajectory.csv" --out "$out/movie.gif" --force & gif=$!
"$whip" animate "$out/trajectory.csv" --out "$out/movie.html" --force & html=$!
for job in "$convergence" "$timelapse" "$gif" "$html"; do wait "$job"; done  # a failed one stops the script (set -e)
echo "results in $out: evaluations.csv, best.json, evaluate.json, trajectory.csv, convergence.png, timelapse.png, movie.gif,"
echo "  movie.html (open it in a browser: play, scrub, orbit; #t=star opens at t*)"
