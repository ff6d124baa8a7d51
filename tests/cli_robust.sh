#!/bin/sh
# Issue 34, item 4 (ctest cli_robust): `whip optimize --robust mean|worst`. The optimiser minimises the
# statistic over motor-noise draws; the same draws for every candidate (common random numbers), so a run
# gives the same numbers on 1 and 2 threads, resumes from its log, and refuses a resume with other draws.
# Independent evidence: the reported statistic equals the mean of `whip evaluate` at each perturbed movement
# is checked in tests/test_robust_objective.cpp; here the CLI's mean is checked against its own draws list.
# Usage: cli_robust.sh WHIP
set -eu
whip=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
args="--task planar --whip short --duration 0.8 --evals 6 --robust mean --robust-draws 3"
# shellcheck disable=SC2086
"$whip" optimize --quiet $args --threads 1 --json --out "$dir/a" > "$dir/a.json"
# shellcheck disable=SC2086
"$whip" optimize --quiet $args --threads 2 --json > "$dir/b.json"
/usr/bin/python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
a, b = (json.load(open(f"{d}/{k}.json")) for k in "ab")
r = a["robust"]
assert r["statistic"] == "mean" and len(r["draws"]) == 3 and r["failed"] == 0, r
assert abs(r["value"] - sum(r["draws"]) / 3) < 1e-15, r
assert a["global_L_star"] == r["value"], (a["global_L_star"], r)
assert a["L_star"] not in r["draws"] and a["L_star"] != r["value"], "L_star must be the nominal movement's"
assert a["params"] == b["params"] and a["robust"] == b["robust"], "1 and 2 threads differ"
best = json.load(open(f"{d}/a/best.json"))
assert best["robust"]["value"] == r["value"] and best["L_star"] == a["L_star"], best
print("robust mean %.6f over %s, nominal L* %.6f" % (r["value"], r["draws"], a["L_star"]))
PY
# A resume with the same settings replays all 6; other draws (seed) are refused.
# shellcheck disable=SC2086
"$whip" optimize --quiet $args --json --out "$dir/a" --resume > "$dir/c.json"
/usr/bin/python3 -c 'import json,sys; c=json.load(open(sys.argv[1])); assert c["replayed_evaluations"] == 6, c' "$dir/c.json"
expect2() {
  set +e
  # shellcheck disable=SC2068
  "$whip" optimize --quiet $@ > /dev/null 2> "$dir/err"
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "FAIL: optimize $*: exit $rc, expected 2"; cat "$dir/err"; exit 1; }
  head -1 "$dir/err"
}
# shellcheck disable=SC2086
expect2 $args --robust-seed 1 --out "$dir/a" --resume
grep -q "robust seed" "$dir/err" || { echo "FAIL: the refused resume does not name the robust seed"; exit 1; }
expect2 --task planar --whip short --evals 6 --robust-draws 3
expect2 --task planar --whip short --evals 6 --robust median
expect2 --task planar --whip short --evals 6 --robust mean --robust-draws 0
expect2 --task planar --whip short --evals 6 --robust mean --robust-noise 0 --robust-noise-duration 0
expect2 --task planar --whip short --evals 6 --robust mean --threads -1
echo "cli_robust: ok"
