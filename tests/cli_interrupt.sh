#!/bin/sh
# Interrupts (issue 23): SIGINT stops `whip optimize` cleanly (exit 130, one
# stderr line, every logged line complete, best.json marked partial) and
# --resume then finishes it with the best.json of an uninterrupted run; SIGTERM
# stops `whip landscape` and `whip sweep` (exit 143, one line; the sweep's
# records are kept and --resume completes it); two SIGINTs exit at once
# (130). Usage: cli_interrupt.sh WHIP SWEEP_SPEC
set -u
whip=$1
spec=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
opt() { "$whip" optimize --task planar --whip fitted --quiet --evals 100 "$@"; }
# wait_lines FILE N PID: until FILE has N lines (PID must still run).
wait_lines() {
  while [ "$(cat "$1" 2>/dev/null | wc -l)" -lt "$2" ]; do
    kill -0 "$3" 2>/dev/null || fail "the run ended before it could be interrupted"
    sleep 0.05
  done
}
one_line() {  # one_line WHAT PATTERN
  [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "^whip: error: interrupted (signal $2)" "$dir/err" ||
    fail "$1: expected one 'whip: error: interrupted' line, got '$(cat "$dir/err")'"
}

# optimize: SIGINT at ~20 evaluations.
opt --out "$dir/full" >/dev/null || fail "uninterrupted optimize: exit $?"
"$whip" optimize --task planar --whip fitted --quiet --evals 100 --out "$dir/int" >/dev/null 2>"$dir/err" &
pid=$!
wait_lines "$dir/int/evaluations.csv" 22 $pid
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "optimize after SIGINT: exit $rc, expected 130; stderr '$(cat "$dir/err")'"
one_line "optimize SIGINT" 2
grep -q '"partial": true' "$dir/int/best.json" || fail "optimize SIGINT: best.json is not marked partial"
[ "$(tail -c 1 "$dir/int/evaluations.csv" | od -An -c | tr -d ' ')" = '\n' ] ||
  fail "optimize SIGINT: the log's last line is torn"
[ -e "$dir/int/.lock" ] && fail "optimize SIGINT: the lock was left behind"
opt --out "$dir/int" --resume >/dev/null || fail "optimize --resume after SIGINT: exit $?"
python3 -c 'import json,sys
a,b=(json.load(open(f)) for f in sys.argv[1:3])
for d in (a,b): d.pop("provenance")
sys.exit(0 if a==b else 1)' "$dir/full/best.json" "$dir/int/best.json" ||
  fail "interrupted and resumed: best.json differs from the uninterrupted run's"
echo "ok: optimize SIGINT: exit 130, best.json partial, log intact; resumed to the uninterrupted best.json"

# Two SIGINTs: the second exits at once.
"$whip" optimize --task planar --whip fitted --quiet --evals 100 --out "$dir/twice" >/dev/null 2>"$dir/err" &
pid=$!
wait_lines "$dir/twice/evaluations.csv" 5 $pid
kill -INT $pid
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "optimize after two SIGINTs: exit $rc, expected 130"
echo "ok: two SIGINTs: exit 130"

# landscape: SIGTERM.
"$whip" landscape --task planar --whip fitted --ranges thesis --step 0.05 --threads 2 --quiet \
  --out "$dir/land.csv" >/dev/null 2>"$dir/err" &
pid=$!
sleep 2
kill -0 $pid 2>/dev/null || fail "the landscape ended before it could be interrupted"
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 143 ] || fail "landscape after SIGTERM: exit $rc, expected 143; stderr '$(cat "$dir/err")'"
one_line "landscape SIGTERM" 15
echo "ok: landscape SIGTERM: exit 143, one line"

# sweep: SIGTERM, then --resume completes it.
"$whip" sweep "$spec" --threads 1 --quiet --out "$dir/sweep" >/dev/null 2>"$dir/err" &
pid=$!
while [ "$(cat "$dir/sweep"/records/*.jsonl 2>/dev/null | wc -l)" -lt 3 ]; do
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
if kill -TERM $pid 2>/dev/null; then
  wait $pid
  rc=$?
  [ $rc -eq 143 ] || fail "sweep after SIGTERM: exit $rc, expected 143; stderr '$(cat "$dir/err")'"
  one_line "sweep SIGTERM" 15
  "$whip" sweep "$spec" --threads 1 --quiet --resume --out "$dir/sweep" >/dev/null || fail "sweep --resume: exit $?"
  echo "ok: sweep SIGTERM: exit 143, one line; --resume completed it"
else
  fail "the sweep ended before it could be interrupted"
fi
