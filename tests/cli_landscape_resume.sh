#!/bin/sh
# whip landscape --resume (issue 23): a run killed with kill -9 at about half
# its rows, then resumed, gives the CSV of an uninterrupted run (provenance
# lines apart); a torn last line is redone; a CSV of another grid is refused.
# Usage: cli_landscape_resume.sh WHIP
set -u
whip=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
core="landscape --task planar --whip fitted --around=-1.367,0.015,1.571,0.054,0.810 --vary phi_1f,D --half-width 0.03
  --step 0.004 --threads 2 --quiet"
args="$core --duration 1.6"
land() { "$whip" $args "$@"; }
rows() { grep -vc '^#' "$1"; }
land --out "$dir/full.csv" >/dev/null || fail "uninterrupted landscape: exit $?"
total=$(($(rows "$dir/full.csv") - 1))
"$whip" $args --out "$dir/killed.csv" >/dev/null 2>&1 &
pid=$!  # whip itself, not a subshell: kill -9 must reach it
while [ "$(rows "$dir/killed.csv" 2>/dev/null || echo 0)" -lt $((total / 2)) ]; do
  kill -0 $pid 2>/dev/null || fail "the landscape ended before it could be killed"
  sleep 0.05
done
kill -9 $pid
wait $pid 2>/dev/null
kept=$(($(rows "$dir/killed.csv") - 1))
printf '0.0001,1.5' >>"$dir/killed.csv"  # a torn last line, as a kill mid-write leaves
land --out "$dir/killed.csv" --resume >/dev/null || fail "landscape --resume: exit $?"
grep -v '^#' "$dir/full.csv" >"$dir/a"
grep -v '^#' "$dir/killed.csv" >"$dir/b"
cmp -s "$dir/a" "$dir/b" || fail "killed at $kept of $total rows and resumed: the CSV differs from the uninterrupted run's"
echo "ok: killed at $kept of $total rows (kill -9), torn line added, resumed: the same CSV"
"$whip" landscape --task planar --whip fitted --duration 1.6 --around=-1.367,0.015,1.571,0.054,0.810 --vary phi_1f,D \
  --half-width 0.03 --step 0.005 --threads 2 --quiet --resume --out "$dir/killed.csv" >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "holds a landscape of other settings (line [0-9]*: 'grid phi_1f 16 values" "$dir/err" ||
  fail "another grid on resume: '$(cat "$dir/err")'"
echo "ok: a CSV of another grid is refused on resume, naming the grid"

# Issue 33: the settings decide, not the command line. Another duration is refused naming it; the thread count,
# --quiet and the order of the options do not count (the same '# setting' lines and hash).
"$whip" $core --duration 1.3 --resume --out "$dir/killed.csv" >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "holds a landscape of other settings (line [0-9]*: 'T 1.6' there, 'T 1.3' here)" "$dir/err" ||
  fail "another duration on resume: '$(cat "$dir/err")'"
"$whip" landscape --threads 1 --vary phi_1f,D --half-width 0.03 --step 0.004 --around=-1.367,0.015,1.571,0.054,0.810 \
  --duration 1.6 --whip fitted --task planar --resume --out "$dir/killed.csv" >/dev/null 2>"$dir/err" ||
  fail "the same settings in another order, on 1 thread, not quiet: '$(cat "$dir/err")'"
cmp -s "$dir/a" "$dir/b" || fail "the resumed CSV changed"
land --out "$dir/other.csv" >/dev/null || fail "a second file: exit $?"
[ "$(grep '^# ' "$dir/full.csv")" = "$(grep '^# ' "$dir/other.csv")" ] || fail "equal settings, other '#' lines"
echo "ok: another duration refused naming T; threads, --quiet and option order change neither the lines nor the hash"

# An existing file is refused without --resume or --force; --force overwrites; a live run's lock is honoured.
land --out "$dir/full.csv" >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "the file already exists: expected --resume to continue it, --force to overwrite it" "$dir/err" ||
  fail "an existing --out without --resume: '$(cat "$dir/err")'"
echo "not a landscape" >"$dir/unrelated.csv"
land --out "$dir/unrelated.csv" >/dev/null 2>&1 && fail "an unrelated file was replaced"
grep -q "not a landscape" "$dir/unrelated.csv" || fail "an unrelated file was changed"
land --out "$dir/unrelated.csv" --force >/dev/null || fail "--force: exit $?"
grep -q "not a landscape" "$dir/unrelated.csv" && fail "--force did not overwrite"
sleep 30 &
holder=$!
echo $holder >"$dir/other.csv.lock"
land --out "$dir/other.csv" --force >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "is in use by another run (pid $holder" "$dir/err" || fail "a live lock: '$(cat "$dir/err")'"
kill $holder
wait $holder 2>/dev/null
rm -f "$dir/other.csv.lock"
[ -e "$dir/full.csv.lock" ] && fail "a finished run left its lock"
echo "ok: an existing file refused, an unrelated one kept; --force overwrites; a live lock refused"
