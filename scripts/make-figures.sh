#!/usr/bin/env bash
# Regenerates the committed figures under docs/figures with exactly the options
# that made them (issue 22). The data goes to out/make-figures/ (git-ignored);
# only the PNGs are written into docs/figures.
#
#   scripts/make-figures.sh               every group (about an hour on 2 cores: the 300 s
#                                         energy runs, the damping-sweep landscape, 3 x 600 + 36 000
#                                         optimiser evaluations)
#   scripts/make-figures.sh GROUP...      only these groups
#   scripts/make-figures.sh --list        the groups, their figures and rough cost
#
# Assumes a built binary (WHIP_BUILD_DIR, default build). Threads: WHIP_THREADS (default 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

whip="${WHIP_BUILD_DIR:-build}/whip"
py=/usr/bin/python3
plots=apps/plots
fig=docs/figures
data=out/make-figures
threads="${WHIP_THREADS:-2}"
mkdir -p "$data" "$fig"

plot_into_figures() {  # NAME COMMAND...: COMMAND --plot $data/NAME.png (its data files stay there), the PNG copied
  local name=$1; shift
  "$@" --plot "$data/$name.png" >/dev/null
  cp "$data/$name.png" "$fig/$name.png"
}

# ---- groups: one function each; the comment line is --list's text ----

group_energy() {  # energy_release_*, energy_excite_*: chapter 4 (about 15 min)
  local release=(--method release --node-counts 1,5,10,15,20 --quiet --json --resume)
  "$whip" energy "${release[@]}" --integrator semi-implicit-euler --dt 1e-4 --out "$data/release_euler_1e-4" >/dev/null
  "$whip" energy "${release[@]}" --integrator semi-implicit-euler --dt 1e-3 --out "$data/release_euler_1e-3" >/dev/null
  "$whip" energy "${release[@]}" --integrator symplectic --dt 1e-4 --out "$data/release_sym_1e-4" >/dev/null
  "$whip" energy "${release[@]}" --integrator symplectic --dt 1e-4 --duration 300 --out "$data/release_sym_1e-4_300" >/dev/null
  for i in semi-implicit-euler rk4 symplectic; do
    "$whip" energy --method excite --node-counts 1,3,5,10,15,20 --integrator $i --dt 1e-4 --quiet --json \
      --resume --out "$data/excite_$i" >/dev/null
  done
  "$whip" energy --method excite --node-counts 1,3,5,10,15,20 --integrator cvode --rtol 1e-10 --atol 1e-12 --quiet \
    --json --resume --out "$data/excite_cvode" >/dev/null
  "$py" $plots/plot_energy.py "$data/release_euler_1e-4" --out $fig/energy_release_euler_1e-4.png --title "release, semi-implicit Euler, h = 1e-4 (cf. figure 4-4)"
  "$py" $plots/plot_energy.py "$data/release_euler_1e-3" --out $fig/energy_release_euler_1e-3.png --title "release, semi-implicit Euler, h = 1e-3"
  "$py" $plots/plot_energy.py "$data/release_sym_1e-4" --panels --out $fig/energy_release_symplectic_1e-4.png --title "release, symplectic, h = 1e-4, 60 s"
  "$py" $plots/plot_energy.py "$data/release_sym_1e-4_300" --panels --out $fig/energy_release_symplectic_1e-4_300s.png --title "release, symplectic, h = 1e-4, 300 s"
  "$py" $plots/plot_energy.py "$data/excite_semi-implicit-euler" --from-time 1.6 --out $fig/energy_excite_euler.png --title "excite (eq. 4.1), semi-implicit Euler, h = 1e-4, 300 s (cf. figure 4-5)"
  "$py" $plots/plot_energy.py "$data/excite_symplectic" --panels --from-time 1.6 --out $fig/energy_excite_symplectic.png --title "excite (eq. 4.1), symplectic, h = 1e-4, 300 s"
  "$py" $plots/plot_energy.py "$data/excite_rk4" --from-time 1.6 --out $fig/energy_excite_rk4.png --title "excite (eq. 4.1), RK4, h = 1e-4, 300 s"
  "$py" $plots/plot_energy.py "$data/excite_cvode" --from-time 1.6 --out $fig/energy_excite_cvode.png --title "excite (eq. 4.1), CVODE BDF rtol 1e-10 atol 1e-12, 300 s"
}

group_work_precision() {  # work_precision: every integrator, N = 10 release (about 30 s)
  "$whip" integrators --quiet --json --out "$data/work_precision.csv" >/dev/null
  "$py" $plots/plot_work_precision.py "$data/work_precision.csv" --out $fig/work_precision.png
}

group_modes() {  # modes_3node, modes_fitted: pole maps and mode shapes (seconds)
  plot_into_figures modes_3node "$whip" modes --nodes 3 --length 0.1 --mass 0.02 --stiffness 0.05 --damping 0.001
  plot_into_figures modes_fitted "$whip" modes --whip fitted
}

group_spectrum() {  # spectrum_3node: figure 5-2, 300 s at 500 Hz per damping (about 20 s)
  plot_into_figures spectrum_3node "$whip" spectrum --nodes 3 --length 0.1 --mass 0.02 --stiffness 0.05 --damping 0.001 --quiet
}

group_decay_fit() {  # decay_fit: figure 6-5 (seconds)
  plot_into_figures decay_fit "$whip" decay-fit
}

group_landscape_short() {  # landscape_short: table 7.4's grid, short whip, b = 0.005 (about 2 min)
  "$whip" landscape --whip short --ranges thesis --threads "$threads" --quiet --force --out "$data/landscape_short.csv" >/dev/null
  "$py" $plots/plot_landscape.py "$data/landscape_short.csv" --out $fig/landscape_short.png
}

group_landscape_sweep() {  # landscape_damping_sweep{,_view}: figure 7-13, four dampings (about 12 min)
  "$whip" landscape --whip short --ranges thesis --damping-sweep --threads "$threads" --quiet --force \
    --out "$data/landscape_sweep.csv" >/dev/null
  "$py" $plots/plot_landscape.py "$data/landscape_sweep.csv" --style map --out $fig/landscape_damping_sweep.png
  "$py" $plots/plot_landscape.py "$data/landscape_sweep.csv" --style surface --thesis-view \
    --out $fig/landscape_damping_sweep_view.png
}

group_compare() {  # compare_convergence, compare_raw_400: figures C-1..C-3 (about 20 min)
  "$whip" compare-optimizers --evals 600 --seeds 5 --threads "$threads" --quiet --out "$data/compare" >/dev/null
  "$py" $plots/plot_convergence.py "$data/compare" --log --out $fig/compare_convergence.png
  "$py" $plots/plot_convergence.py "$data/compare" --raw --seed 0 --from-eval 400 --ymax 0.5 --out $fig/compare_raw_400.png
}

group_convergence() {  # convergence_direct_l, convergence_short_threshold: figures 7-10, 7-11 (about 5 min)
  for w in short medium long; do
    "$whip" optimize --task planar --whip $w --evals 600 --out "$data/$w" --quiet --force >/dev/null
  done
  "$py" $plots/plot_convergence.py "$data/short" "$data/medium" "$data/long" \
    --labels "short whip (DIRECT-L),medium whip (DIRECT-L),long whip (DIRECT-L)" --ymax 1.0 \
    --out $fig/convergence_direct_l.png
  "$py" $plots/plot_convergence.py "$data/short" --threshold 0.05 --ymax 0.3 --parameters \
    --out $fig/convergence_short_threshold.png
}

group_timelapse() {  # timelapse_short, timelapse_short_strip, timelapse_fitted: figures 7-9, 7-14 (seconds)
  "$whip" evaluate --task planar --whip short --params=-1.312,1.670,1.565,0.000,0.667 \
    --out "$data/traj_short.csv" --sample-rate 200 --json >"$data/traj_short.json"
  "$py" $plots/plot_timelapse.py "$data/traj_short.csv" --title "short whip, thesis optimum (table 7.3)" \
    --out $fig/timelapse_short.png
  "$py" $plots/plot_timelapse.py "$data/traj_short.csv" --strip --count 10 \
    --title "short whip, thesis optimum (table 7.3)" --out $fig/timelapse_short_strip.png
  "$whip" evaluate --task planar --whip fitted --params=-1.367,0.015,1.571,0.054,0.810 \
    --out "$data/traj_fitted.csv" --sample-rate 200 --json >"$data/traj_fitted.json"
  "$py" $plots/plot_timelapse.py "$data/traj_fitted.csv" --title "fitted whip, thesis optimum (table 7.5)" \
    --out $fig/timelapse_fitted.png
}

group_animate_frame() {  # animate_frame: whip animate --frame, fitted whip at table 7.5's optimum (about 30 s)
  mkdir -p "$data/anim"
  "$whip" evaluate --task planar --whip fitted --params=-1.367,0.015,1.571,0.054,0.810 \
    --out "$data/anim/trajectory.csv" --sample-rate 200 >/dev/null
  "$whip" animate "$data/anim/trajectory.csv" --out "$data/anim/movie.gif" --slow 2 --frame $fig/animate_frame.png \
    --force >/dev/null
}

group_main_job() {  # main_job: the README's picture, the time-lapse of scripts/run-default.sh's result (about 1 min)
  WHIP_OUT="$data/fitted" ./scripts/run-default.sh >/dev/null
  cp "$data/fitted/timelapse.png" $fig/main_job.png
}

group_viewer() {  # viewer: whip animate --out FILE.html in headless Chromium at t*, fitted whip at table 7.5's optimum (seconds)
  mkdir -p "$data/viewer"
  "$whip" evaluate --task planar --whip fitted --params=-1.367,0.015,1.571,0.054,0.810 \
    --out "$data/viewer/trajectory.csv" --sample-rate 200 >/dev/null
  "$whip" animate "$data/viewer/trajectory.csv" --out "$data/viewer/movie.html" --force >/dev/null
  chromium --headless --no-sandbox --user-data-dir="$data/viewer/profile" --window-size=1200,760 --hide-scrollbars \
    --virtual-time-budget=2000 --screenshot="$PWD/$fig/viewer.png" "file://$PWD/$data/viewer/movie.html#t=star" 2>/dev/null
}

group_spatial() {  # spatial_motion_t{1,2,3}, spatial_arm_paths_t{1,2,3}: figures 8-4..8-9 at table 8.2 (seconds)
  for t in 1 2 3; do
    "$whip" evaluate --task spatial --target-index $t --params thesis --out "$data/t$t.csv" --sample-rate 200 >/dev/null
    "$py" $plots/plot_spatial.py "$data/t$t.csv" --target-index $t --out $fig/spatial_motion_t$t.png
    "$py" $plots/plot_spatial.py "$data/t$t.csv" --target-index $t --arm-paths --out $fig/spatial_arm_paths_t$t.png
  done
}

group_spatial_slice() {  # spatial_slice_t1: L* over phi_1f, phi_4f about T1's optimum (about 3 min)
  "$whip" landscape --task spatial --target-index 1 --around thesis --vary phi_1f,phi_4f --half-width 0.1 --step 0.02 \
    --threads "$threads" --quiet --force --out "$data/slice_t1.csv" >/dev/null
  "$py" $plots/plot_landscape.py "$data/slice_t1.csv" --dpi 80 --out $fig/spatial_slice_t1.png
}

group_spatial_direct() {  # spatial_direct_{motion,arm_paths}_t1, spatial_direct_convergence: run-spatial.sh T1 (about 5 min)
  WHIP_TARGET=1 WHIP_EVALS=600 WHIP_OUT="$data/spatial_t1" ./scripts/run-spatial.sh >/dev/null
  cp "$data/spatial_t1/motion.png" $fig/spatial_direct_motion_t1.png
  cp "$data/spatial_t1/arm_paths.png" $fig/spatial_direct_arm_paths_t1.png
  cp "$data/spatial_t1/convergence.png" $fig/spatial_direct_convergence.png
}

group_long_two() {  # long_two_submovements, long_two_timelapse: docs/results.md (issue 16), long whip, two submovements (seconds)
  local p
  p=$("$py" -c "import json; r=[r for r in json.load(open('data/movements/best_known.json'))['results'] if r['whip']=='long' and r['movement']=='two'][0]; print(','.join(map(repr, r['params'])))")
  "$whip" evaluate --task planar --whip long --movement two --params="$p" --out "$data/long_two.csv" \
    --sample-rate 500 >/dev/null
  "$py" $plots/plot_submovements.py "$data/long_two.csv" --params="$p" --out $fig/long_two_submovements.png
  "$py" $plots/plot_timelapse.py "$data/long_two.csv" --out $fig/long_two_timelapse.png
}

group_taper() {  # taper: tapered whips, peak tip speed and L* against m_N/m_1 (docs/studies.md; 2 x 7 x 600 + 2 x 7 x 300 evaluations, about 25 min on 2 cores)
  local s
  for s in taper_tip_speed_uniform taper_tip_speed_mass_scaled taper_l_star_uniform taper_l_star_mass_scaled; do
    "$whip" sweep data/sweeps/$s.json --out "$data/taper/$s" --threads "$threads" --resume --quiet >/dev/null
  done
  "$py" scripts/check-tip-speed.py "$data/taper/taper_tip_speed_uniform" "$data/taper/taper_tip_speed_mass_scaled" \
    --whip "$whip" --json "$data/taper_check.json" >/dev/null || [ $? -eq 1 ]  # 1: a row fails at 1 % (docs/studies.md)
  "$py" $plots/plot_taper.py "$data/taper" --check "$data/taper_check.json" --out $fig/taper.png >/dev/null
}

group_impedance() {  # impedance: L*(c), fitted whip and T1, both damping rules, docs/studies.md (about 46 min on one core)
  local s
  for s in impedance_fitted_proportional impedance_fitted_constant_ratio impedance_t1_proportional \
           impedance_t1_constant_ratio; do  # --resume: a finished folder is only merged again
    "$whip" sweep data/sweeps/$s.json --out "$data/studies/$s" --threads "$threads" --resume >/dev/null
  done
  "$py" $plots/plot_impedance.py "$data/studies" --out $fig/impedance.png --json "$data/impedance.json" >/dev/null
}

group_motor_noise() {  # motor_noise: motor-noise robustness, ten 2000-draw sweeps, docs/studies.md (about 15 min on one core)
  local s
  for s in motor_noise motor_noise_0.0025 motor_noise_0.005 motor_noise_0.02 motor_noise_short motor_noise_medium \
           motor_noise_long motor_noise_spatial_1 motor_noise_spatial_2 motor_noise_spatial_3; do
    "$whip" sweep data/sweeps/$s.json --out "$data/motor_noise/$s" --threads "$threads" --resume --quiet >/dev/null
  done
  "$py" $plots/plot_motor_noise.py "$data/motor_noise" --out $fig/motor_noise.png --json "$data/motor_noise.json" >/dev/null
}

groups=$(declare -F | sed -n 's/^declare -f group_//p')
if [ "${1:-}" = "--list" ]; then
  for g in $groups; do printf '%-18s %s\n' "$g" "$(grep -m1 "^group_$g()" "$0" | sed 's/.*{  # //')"; done
  exit 0
fi
chosen=("$@")
[ ${#chosen[@]} -gt 0 ] || chosen=($groups)
for g in "${chosen[@]}"; do
  declare -F "group_$g" >/dev/null || { echo "make-figures: group '$g' is unknown: expected one of" $groups >&2; exit 2; }
done
for g in "${chosen[@]}"; do
  start=$(date +%s)
  "group_$g"
  echo "make-figures: $g done in $(( $(date +%s) - start )) s"
done
