#!/bin/sh
# The ball shoulder at the command line (issue 37; run by ctest with the whip
# binary): info's shoulder, the trajectory CSV's quaternion columns, the MJCF
# ball joint, simulate with the quaternion in --q, a movement through the angle
# shoulder's gimbal (exit 3 naming J1/J3 with angles, a run with the ball), and
# the refusals (planar task, unknown shoulder) with exit 2.
whip="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$whip" info --whip short --arm spatial --shoulder ball --json | grep -q '"shoulder": "ball"' || fail "info: no shoulder ball"
"$whip" info --whip short --arm spatial --json | grep -q '"shoulder"' && fail "info: angle shoulder gained a key"
"$whip" evaluate --task spatial --whip short --shoulder ball --params thesis --duration 0.5 --out "$dir/t.csv" \
  >/dev/null || fail "evaluate --out: exit $?"
grep -v '^#' "$dir/t.csv" | head -1 | grep -q '^t,theta_w,theta_x,theta_y,theta_z,theta_4,phi_w,phi_x,phi_y,phi_z,phi_4,tau_1,' ||
  fail "CSV header: '$(grep -v '^#' "$dir/t.csv" | head -1 | cut -c1-120)'"
"$whip" export-mjcf --whip short --arm spatial --shoulder ball --out "$dir/b.xml" || fail "export-mjcf: exit $?"
grep -q '<joint name="shoulder" type="ball"' "$dir/b.xml" || fail "no MJCF ball joint"
q="0.9,0.1,0.3,0.2,0.5$(printf ',0%.0s' $(seq 1 20))"
"$whip" simulate --whip short --arm spatial --shoulder ball --q "$q" --duration 0.01 --json >/dev/null 2>"$dir/err" &&
  fail "simulate accepted a non-unit quaternion"
grep -q "unit quaternion" "$dir/err" || fail "simulate non-unit: '$(cat "$dir/err")'"
gimbal="--params=-1.2,-1.2,0,0.8,1.2,-1.5707963,0.5,0.5,0.4"
"$whip" evaluate --task spatial --target-index 2 $gimbal --duration 2 2>"$dir/err" >/dev/null
[ $? -eq 3 ] && grep -q "shoulder J1/J3 aligned (θ₂ = -1.5" "$dir/err" || fail "angle gimbal: '$(cat "$dir/err")'"
grep -q "node" "$dir/err" && fail "the gimbal failure names a node: '$(cat "$dir/err")'"
"$whip" evaluate --task spatial --target-index 2 $gimbal --duration 2 --shoulder ball >/dev/null ||
  fail "ball through the gimbal: exit $?"
"$whip" evaluate --task planar --whip fitted --params=-1.367,0.015,1.571,0.054,0.810 --shoulder ball 2>"$dir/err"
[ $? -eq 2 ] && grep -q -- "--shoulder ball with --arm planar" "$dir/err" || fail "planar: '$(cat "$dir/err")'"
"$whip" info --whip short --arm spatial --shoulder knee 2>"$dir/err"
[ $? -eq 2 ] && grep -q "expected angles or ball" "$dir/err" || fail "knee: '$(cat "$dir/err")'"
echo "cli_ball_shoulder: ok"
