#!/bin/sh
# scripts/results-runs.sh and scripts/results-equal-budget.py on a tiny budget
# (issue 16, acceptance 2): every family of a task gets the same search; a run
# whose run.json is missing (killed) is resumed, not restarted, and gives the
# same result; the collected table names the winner and the margin, and
# --check reruns the stored points and fails on a table that does not match.
# Usage: cli_results_runs.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
runs() {
  WHIP_BUILD_DIR="$build" WHIP_OUT="$dir/runs" WHIP_TASKS=short WHIP_FAMILIES="single two oscillation" \
    WHIP_EVALS=7 WHIP_POLISH=5 bash "$src/scripts/results-runs.sh" >"$dir/log" 2>&1 || fail "results-runs.sh: $(cat "$dir/log")"
}
field() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
runs
for f in single two oscillation; do
  [ "$(field "$dir/runs/short_$f/run.json" evaluations)" -eq 12 ] || fail "short_$f: not 7 + 5 evaluations"
  [ "$(field "$dir/runs/short_$f/run.json" movement)" = "$f" ] || fail "short_$f: movement"
done
runs
grep -q "short_two done" "$dir/log" || fail "a finished run was not skipped: $(cat "$dir/log")"
L=$(field "$dir/runs/short_two/run.json" L_star)
rm "$dir/runs/short_two/run.json" "$dir/runs/short_two/best.json"
runs
grep -q "short_two: .* --resume" "$dir/log" || fail "the killed run was not resumed: $(cat "$dir/log")"
[ "$(field "$dir/runs/short_two/run.json" simulated_evaluations)" -eq 0 ] || fail "the resumed run simulated again"
[ "$(field "$dir/runs/short_two/run.json" L_star)" = "$L" ] || fail "resumed L* differs from $L"

printf 'before\n<!-- equal-budget:begin (written by scripts/results-equal-budget.py) -->\nold\n<!-- equal-budget:end -->\nafter\n' >"$dir/r.md"
py() { python3 "$src/scripts/results-equal-budget.py" --whip "$build/whip" --runs "$dir/runs" --data "$dir/eq.json" \
  --markdown "$dir/r.md" "$@"; }
py >"$dir/log" 2>&1 || fail "collect: $(cat "$dir/log")"
head -1 "$dir/r.md" | grep -q '^before$' && tail -1 "$dir/r.md" | grep -q '^after$' || fail "text outside the markers changed"
grep -q '^| planar short | direct-l 7 + bobyqa 5 = 12 | ' "$dir/r.md" || fail "no planar short row: $(cat "$dir/r.md")"
best=$(python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["results"]; print(min(r, key=lambda c: c["L_star"])["movement"])' "$dir/eq.json")
grep -q "^| planar short | .* | $best | [0-9.]* mm ([0-9]* %) over " "$dir/r.md" || fail "winner $best not named: $(cat "$dir/r.md")"
grep -q "Wins at equal budget: .*\`$best\` wins on 1 (planar short)" "$dir/r.md" || fail "no wins line"
py --check >"$dir/log" 2>&1 || fail "check: $(cat "$dir/log")"
[ "$(grep -c ' ok$' "$dir/log")" -eq 3 ] || fail "check did not rerun 3 points: $(cat "$dir/log")"
sed -i 's/| planar short | direct-l/| planar short | direct-x/' "$dir/r.md"
py --check >"$dir/log" 2>&1 && fail "check passed on an edited table"
grep -q "differs from the one" "$dir/log" || fail "check: $(cat "$dir/log")"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); d["results"][0]["L_star"]+=1e-6; json.dump(d, open(sys.argv[1],"w"))' "$dir/eq.json"
py --check >"$dir/log" 2>&1 && fail "check passed on a changed L*"
grep -q "MISMATCH" "$dir/log" || fail "check: $(cat "$dir/log")"
echo "results-runs.sh and results-equal-budget.py: ok"
