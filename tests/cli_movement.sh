#!/bin/sh
# Movement families and the global-then-local optimiser at the command line (run
# by ctest with the whip binary): the split of evaluations between the phases in
# the JSON and in evaluations.csv, and bad input exiting 2 on one line.
whip="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }
dir=$(mktemp -d)
err="$dir/err"
trap 'rm -rf "$dir"' EXIT

out=$("$whip" optimize --task planar --whip short --movement two --evals 9 --polish bobyqa --polish-evals 24 \
  --polish-starts 2 --out "$dir/run" --quiet --json 2>"$err") || fail "optimize --polish: exit $?, $(cat "$err")"
field() { printf '%s' "$out" | python3 -c 'import json,sys; print(json.dumps(json.load(sys.stdin)[sys.argv[1]]))' "$1"; }
g=$(field global_evaluations) p=$(field polish_evaluations) n=$(field evaluations)
[ "$g" -ge 1 ] && [ "$p" -ge 2 ] && [ $((g + p)) -eq "$n" ] || fail "split global $g + polish $p != $n"
[ "$(field movement)" = '"two"' ] || fail "movement $(field movement), expected \"two\""
csv="$dir/run/evaluations.csv"
grep -q '^index,.*,L,wall_s,ok,phase$' "$csv" || fail "evaluations.csv header: $(head -2 "$csv")"
[ "$(grep -c ',global$' "$csv")" -eq "$g" ] || fail "evaluations.csv: $(grep -c ',global$' "$csv") global rows, expected $g"
[ "$(grep -c ',polish-[12]$' "$csv")" -eq "$p" ] || fail "evaluations.csv: polish rows != $p"
grep -q ',polish-2$' "$csv" || fail "evaluations.csv: no polish-2 row (two starts)"
printf '%s' "$out" | grep -q '"L_star_continuous":' || fail "no L_star_continuous in the JSON"

"$whip" evaluate --task planar --movement three --params=1 2>"$err"
rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$err")" -eq 1 ] && grep -q "movement 'three' is unknown" "$err" ||
  fail "--movement three: exit $rc, stderr '$(cat "$err")'"
"$whip" optimize --task planar --movement two --duration 2 --evals 3 2>"$err"
rc=$?
[ $rc -eq 2 ] && grep -q "error: --duration 2 s: .*expected a duration >= 2.5" "$err" || fail "--duration 2 with two: exit $rc, stderr '$(cat "$err")'"
echo "ok"
