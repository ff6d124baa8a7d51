#!/usr/bin/env bash
# The spatial whip task (thesis ch. 8) for one target: a DIRECT-L optimisation
# (600 evaluations by default), the best movement's trajectory, and the plots
# of figures 8-4 to 8-9 (motion in four views; elbow and hand paths), plus the
# same plots for table 8.2's own optimum. Assumes a built binary.
#   WHIP_TARGET  target index 1, 2 or 3 (default 1)
#   WHIP_EVALS   evaluation budget (default 600)
#   WHIP_OUT     output folder (default out/spatial_t<target>)
#   WHIP_BUILD_DIR  build folder (default build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

whip="${WHIP_BUILD_DIR:-build}/whip"
target="${WHIP_TARGET:-1}"
evals="${WHIP_EVALS:-600}"
out="${WHIP_OUT:-out/spatial_t$target}"
python=/usr/bin/python3
[ -x "$python" ] || python=python3
task=(--task spatial --whip fitted --target-index "$target")

"$whip" optimize "${task[@]}" --algorithm direct-l --evals "$evals" --out "$out"
params=$("$python" -c 'import json,sys; print(",".join(repr(x) for x in json.load(open(sys.argv[1]))["params"]))' "$out/best.json")
"$whip" evaluate "${task[@]}" --params="$params" --out "$out/trajectory.csv" --sample-rate 200
"$whip" evaluate "${task[@]}" --params thesis --out "$out/thesis_trajectory.csv" --sample-rate 200
"$python" apps/plots/plot_convergence.py "$out" --log --out "$out/convergence.png"  # log L: the last 0.1 m matter
for run in trajectory thesis_trajectory; do
  "$python" apps/plots/plot_spatial.py "$out/$run.csv" --target-index "$target" --out "$out/${run%trajectory}motion.png"
  "$python" apps/plots/plot_spatial.py "$out/$run.csv" --target-index "$target" --arm-paths --out "$out/${run%trajectory}arm_paths.png"
done
echo "results in $out: evaluations.csv, best.json, trajectory.csv, convergence.png, motion.png, arm_paths.png (thesis_*: table 8.2's optimum)"
