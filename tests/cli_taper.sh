#!/bin/sh
# The tapered-whip study's tools (issue 19): a two-point tip-speed sweep over the
# taper (optimize points, 8 evaluations, 0.8 s), then scripts/check-tip-speed.py on
# its merged table: it passes at 1 % (each optimum re-run through `whip evaluate
# --taper R --taper-stiffness RULE` gives the sweep's own speed at h), and fails
# (exit 1) at a tolerance below the h/2 difference, and on a folder with no table (exit 2).
# Usage: cli_taper.sh WHIP CHECK_SCRIPT
set -u
whip=$1
check=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat >"$dir/spec.json" <<'JSON'
{"task": {"task": "planar", "whip": "fitted", "duration": 0.8, "taper_stiffness": "mass-scaled"}, "point": "optimize",
 "optimizer": {"evals": 8, "objective": "tip-speed"},
 "parameters": [{"name": "taper", "from": 0.1, "to": 1, "count": 2, "spacing": "log"}]}
JSON
"$whip" sweep "$dir/spec.json" --out "$dir/s" --threads 1 --quiet >/dev/null || fail "sweep: exit $?"
head -2 "$dir/s/table.csv" | tail -1 | grep -q "tip_speed_max,t_tip_speed_max" || fail "the table has no tip_speed_max column"
/usr/bin/python3 "$check" "$dir/s" --whip "$whip" --json "$dir/rows.json" >"$dir/out.txt" || { cat "$dir/out.txt"; fail "check at 1 %: exit $?"; }
grep -q "2 of 2 optima pass" "$dir/out.txt" || fail "expected 2 of 2 optima to pass: $(cat "$dir/out.txt")"
/usr/bin/python3 "$check" "$dir/s" --whip "$whip" --tolerance 1e-12 >"$dir/out2.txt"
[ $? -eq 1 ] || fail "check at 1e-12: expected exit 1 (h and h/2 differ)"
/usr/bin/python3 "$check" "$dir" --whip "$whip" >/dev/null 2>&1
[ $? -eq 2 ] || fail "check on a folder without a table: expected exit 2"
echo "ok: $(tail -1 "$dir/out.txt")"
