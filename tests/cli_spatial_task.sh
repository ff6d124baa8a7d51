#!/bin/sh
# The spatial task at the command line (run by ctest with the whip binary):
# table 8.2's T1 with point masses (r = 0) passes the handle singularity at
# ~1.61 s and completes (exit 0) with L* = 0.04987 (this program's output
# today, a regression lock; test_spatial_task.cpp holds the independent
# checks: ABA against CRBA there, the r = 0.012 path); a posture that puts the
# straight-down handle at beta = pi/2 exits 3; bad input exits 2.
whip="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }
err=$(mktemp)
trap 'rm -f "$err"' EXIT

out=$("$whip" evaluate --task spatial --target-index 1 --params thesis --node-radius 0 --json 2>"$err")
rc=$?
[ $rc -eq 0 ] || fail "r = 0 T1: exit $rc, expected 0 (the run completes); stderr: $(cat "$err")"
L=$(printf '%s' "$out" | sed -n 's/.*"L_star":\([0-9.eE+-]*\).*/\1/p')
awk -v L="$L" 'BEGIN { exit !(L > 0.04982 && L < 0.04992) }' || fail "r = 0 T1: L* = '$L', expected 0.04987 +- 5e-5"

"$whip" evaluate --task spatial --params=-0.4,0,0,-1.1707963267948966,-0.4,0,0,-1.1707963267948966,0.8 2>"$err"
rc=$?
[ $rc -eq 3 ] || fail "singular straight-down handle: exit $rc, expected 3"
[ "$(wc -l <"$err")" -eq 1 ] && grep -q "two-hinge singularity (beta = +1.570796)" "$err" ||
  fail "singular straight-down handle: stderr '$(cat "$err")'"

"$whip" evaluate --task spatial --target-index 4 --params thesis 2>"$err"
rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$err")" -eq 1 ] && grep -q "target index 4" "$err" ||
  fail "--target-index 4: exit $rc, stderr '$(cat "$err")'"
"$whip" evaluate --task planar --params thesis 2>"$err"
[ $? -eq 2 ] && grep -q "expected --task spatial" "$err" || fail "planar --params thesis: stderr '$(cat "$err")'"
echo "spatial CLI checks passed"
