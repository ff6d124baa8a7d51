#!/bin/sh
# apps/plots/plot_submovements.py and plot_timelapse.py on a `whip evaluate
# --out` CSV (with its '#' provenance line), as docs/results.md runs
# them for the figures of the long whip's best `two` movement (issue 16,
# acceptance 5): each writes a non-empty PNG. Usage: plot_submovements.sh WHIP SOURCE_DIR
set -u
whip=$1 src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
P=0.0,0.5,1.0,1.2,2.0,0.8,0.4,0.5,0.3  # a two movement of the planar arm: phi_i, phi_m, phi_f, D1, b2_frac, D2_extra
"$whip" evaluate --task planar --whip short --movement two --params=$P --out "$dir/t.csv" \
  --sample-rate 200 >/dev/null || fail "evaluate: exit $?"
head -1 "$dir/t.csv" | grep -q '^#' || fail "the trajectory has no provenance line (this test expects one)"
/usr/bin/python3 "$src/apps/plots/plot_submovements.py" "$dir/t.csv" --params=$P --title t --out "$dir/s.png" ||
  fail "plot_submovements.py: exit $?"
/usr/bin/python3 "$src/apps/plots/plot_timelapse.py" "$dir/t.csv" --title t --out "$dir/l.png" >/dev/null ||
  fail "plot_timelapse.py: exit $?"
[ -s "$dir/s.png" ] && [ -s "$dir/l.png" ] || fail "empty figure"
/usr/bin/python3 "$src/apps/plots/plot_submovements.py" "$dir/t.csv" --params=1,2 --out "$dir/x.png" 2>"$dir/err" &&
  fail "plot_submovements.py accepted 2 parameters"
grep -q "expected 3 n + 3" "$dir/err" || fail "bad --params: '$(cat "$dir/err")'"
echo "plot_submovements.py, plot_timelapse.py: ok"
