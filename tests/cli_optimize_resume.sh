#!/bin/sh
# whip optimize --resume (issue 23): a run killed with kill -9 and resumed gives
# the best.json of an uninterrupted run, simulating only what was not logged;
# --evals may grow on resume; a folder with a log is refused without --resume
# or --force; a folder in use is refused by its lock; other settings are refused
# naming the setting. Usage: cli_optimize_resume.sh WHIP [EVALS]: the run has
# EVALS evaluations (default 120; the acceptance run of issue 23 is 600) and is
# killed at about 30 % of them.
set -u
whip=$1
evals=${2:-120}
grown=$((evals + 30))
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run() { "$whip" optimize --task planar --whip fitted --quiet "$@"; }
# best.json without its provenance (the date and the command line name the run).
same_best() {
  python3 -c 'import json,sys
a,b=(json.load(open(f)) for f in sys.argv[1:3])
for d in (a,b): d.pop("provenance")
sys.exit(0 if a==b else 1)' "$1" "$2"
}
field() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }

run --evals $evals --out "$dir/full" >/dev/null || fail "uninterrupted run: exit $?"

"$whip" optimize --task planar --whip fitted --quiet --evals $evals --out "$dir/killed" >/dev/null 2>&1 &
pid=$!  # whip itself, not a subshell: kill -9 must reach it
while [ "$(cat "$dir/killed/evaluations.csv" 2>/dev/null | wc -l)" -lt $((evals * 3 / 10 + 2)) ]; do
  kill -0 $pid 2>/dev/null || fail "the run ended before it could be killed"
  sleep 0.05
done
kill -9 $pid
wait $pid 2>/dev/null
logged=$(($(wc -l <"$dir/killed/evaluations.csv") - 2))
[ -e "$dir/killed/best.json" ] && fail "the killed run wrote best.json"
run --evals $evals --out "$dir/killed" >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "expected --resume to continue it, --force to overwrite it" "$dir/err" ||
  fail "a second run without --resume: '$(cat "$dir/err")'"
run --evals $evals --out "$dir/killed" --resume --json >"$dir/resumed.json" || fail "--resume: exit $?"
same_best "$dir/full/best.json" "$dir/killed/best.json" || fail "killed and resumed: best.json differs from the uninterrupted run's"
replayed=$(field "$dir/resumed.json" replayed_evaluations)
simulated=$(field "$dir/resumed.json" simulated_evaluations)
[ "$replayed" -ge "$logged" ] && [ $((replayed + simulated)) -eq $evals ] ||
  fail "replayed $replayed, simulated $simulated, logged $logged: expected the logged ones replayed, the rest simulated"
echo "ok: $evals evaluations, killed after $logged logged; resumed: $replayed replayed, $simulated simulated; the same best.json"

# A larger budget on resume continues the run: the same as a fresh run of that budget.
run --evals $grown --out "$dir/more" >/dev/null || fail "$grown evaluations: exit $?"
run --evals $grown --out "$dir/full" --resume --json >"$dir/grown.json" || fail "--resume --evals $grown: exit $?"
same_best "$dir/more/best.json" "$dir/full/best.json" || fail "--evals grown on resume: best.json differs from a fresh $grown-evaluation run's"
[ "$(field "$dir/grown.json" simulated_evaluations)" -eq 30 ] || fail "--evals $grown on a $evals-evaluation log: expected 30 simulated"
echo "ok: --evals $evals -> $grown on resume: 30 simulated, the best.json of a fresh $grown-evaluation run"

# Other settings, a live lock, --force.
run --evals $evals --algorithm sbplx --out "$dir/killed" --resume >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "holds the log of other settings (line .*sbplx" "$dir/err" || fail "other algorithm: '$(cat "$dir/err")'"
sleep 30 &
holder=$!
echo $holder >"$dir/killed/.lock"
run --evals 5 --out "$dir/killed" --force >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "in use by another run (pid $holder" "$dir/err" || fail "a live lock: '$(cat "$dir/err")'"
kill $holder
wait $holder 2>/dev/null
run --evals 5 --out "$dir/killed" --force >/dev/null || fail "--force after the lock's owner ended: exit $?"
[ "$(($(wc -l <"$dir/killed/evaluations.csv") - 2))" -eq 5 ] || fail "--force: expected a new 5-evaluation log"
[ -e "$dir/killed/.lock" ] && fail "the lock was left behind"
echo "ok: other settings refused naming the line; a live lock refused; a stale one taken over; --force overwrites"

# The main job's rerun (issue 31, scripts/run-default.sh passes --resume): --resume into a new folder starts
# fresh, and the same command again replays the finished run at once, with the same best.json and L*.
run --evals 40 --out "$dir/rerun" --resume >"$dir/first.txt" || fail "--resume into a new folder: exit $?"
run --evals 40 --out "$dir/rerun" --resume >"$dir/second.txt" || fail "the rerun: exit $?"
grep -q "^resumed: 40 evaluations replayed from .*, 0 simulated (the run had finished: nothing left to do)" \
  "$dir/second.txt" || fail "the rerun does not say it replayed the finished run: $(cat "$dir/second.txt")"
[ "$(grep '^L\* = ' "$dir/first.txt")" = "$(grep '^L\* = ' "$dir/second.txt")" ] && grep -q '^L\* = ' "$dir/first.txt" ||
  fail "the rerun's L* line differs: '$(grep '^L' "$dir/first.txt")' then '$(grep '^L' "$dir/second.txt")'"
grep -q "^resumed" "$dir/first.txt" && fail "the first run says it resumed"
echo "ok: --resume reruns: a new folder starts fresh, a finished run is replayed with the same L*"
