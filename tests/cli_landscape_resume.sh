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
land() {
  "$whip" landscape --task planar --whip fitted --duration 1.6 --around=-1.367,0.015,1.571,0.054,0.810 --vary phi_1f,D \
    --half-width 0.03 --step 0.004 --threads 2 --quiet "$@"
}
rows() { grep -vc '^#' "$1"; }
land --out "$dir/full.csv" >/dev/null || fail "uninterrupted landscape: exit $?"
total=$(($(rows "$dir/full.csv") - 1))
land --out "$dir/killed.csv" >/dev/null 2>&1 &
pid=$!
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
[ $? -eq 2 ] && grep -q "resumed landscape row [0-9]* .*expected the point" "$dir/err" || fail "another grid on resume: '$(cat "$dir/err")'"
echo "ok: a CSV of another grid is refused on resume"
