#!/bin/sh
# Direction nodes at the command line (issue 15; run by ctest with the whip
# binary): --node-joint direction and "node_joint" in model files, nq numbers
# (quaternions) for --q and nv for --qd, the CSV's quaternion columns, info's node_joint, the
# planar release at --angle 0.4 landing where hinge2's does (1e-9 m), and the
# refusals (MJCF export, symplectic, a non-unit direction) with exit 2.
whip="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
chain="--nodes 3 --length 0.1 --mass 0.1 --node-radius 0"

out=$("$whip" info $chain --node-joint direction --json) || fail "info: exit $?"
printf '%s' "$out" | grep -q '"node_joint": "direction"' || fail "info: no node_joint direction in '$out'"
printf '%s' "$out" | grep -q '"nq": 12' || fail "info: nq is not 12"
printf '%s' "$out" | grep -q '"dof": 6' || fail "info: dof is not 6"

printf '{"whip": {"nodes": 3, "length": 0.1, "mass": 0.1, "node_radius": 0, "node_joint": "direction"}}' >"$dir/m.json"
"$whip" info --model "$dir/m.json" --json | grep -q '"node_joint": "direction"' || fail "model file node_joint"
printf '{"whip": {"nodes": 3, "length": 0.1, "mass": 0.1, "node_joint": "ball"}}' >"$dir/bad.json"
"$whip" info --model "$dir/bad.json" 2>"$dir/err"
[ $? -eq 2 ] && grep -q "node_joint" "$dir/err" || fail "model file node_joint ball: stderr '$(cat "$dir/err")'"

# The planar release: both node joints put the tip at the same place after 0.5 s.
tip() { printf '%s' "$1" | sed -n 's/.*"tip_end":\[\([^]]*\)\].*/\1/p'; }
a=$("$whip" simulate $chain --spatial --angle 0.4 --duration 0.5 --integrator rk4 --dt 1e-5 --json) || fail "hinge2 release"
b=$("$whip" simulate $chain --node-joint direction --angle 0.4 --duration 0.5 --integrator rk4 --dt 1e-5 \
      --json --out "$dir/d.csv") || fail "direction release: exit $?"
printf '%s\n%s\n' "$(tip "$a")" "$(tip "$b")" | awk -F, 'NR == 1 { x = $1; y = $2; z = $3 }
  NR == 2 { d = sqrt(($1 - x)^2 + ($2 - y)^2 + ($3 - z)^2); if (!(d <= 1e-9)) { print "tip distance " d; exit 1 } }' ||
  fail "release --angle 0.4: tips '$(tip "$a")' and '$(tip "$b")' differ by more than 1e-9 m"
grep -v '^#' "$dir/d.csv" | head -1 | grep -q '^t,quat1_w,quat1_x,quat1_y,quat1_z,quat2_w,.*,quat3_z,qd1,' ||
  fail "CSV header: '$(grep -v '^#' "$dir/d.csv" | head -1)'"

# --q takes nq numbers (unit quaternions w, x, y, z), --qd nv.
q="1,0,0,0,0.6,0.8,0,0,1,0,0,0"
"$whip" simulate $chain --node-joint direction --q "$q" --qd 1,0,0,0,0,0 --duration 0.01 --json >/dev/null ||
  fail "--q of 12 numbers, --qd of 6"
"$whip" simulate $chain --node-joint direction --q 0,0,0,0,0,0 --duration 0.01 2>"$dir/err"
[ $? -eq 2 ] || fail "--q with nv numbers: expected exit 2"
"$whip" simulate $chain --node-joint direction --q "1,0,0,0,2,0,0,0,1,0,0,0" --duration 0.01 2>"$dir/err"
[ $? -eq 2 ] && grep -q "unit quaternion" "$dir/err" || fail "non-unit --q: stderr '$(cat "$dir/err")'"

"$whip" simulate $chain --node-joint direction --angle 0.4 --duration 0.01 --integrator symplectic 2>"$dir/err"
[ $? -eq 2 ] && [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "direction node" "$dir/err" ||
  fail "symplectic: stderr '$(cat "$dir/err")'"
"$whip" export-mjcf $chain --node-joint direction --out "$dir/x.xml" 2>"$dir/err"
[ $? -eq 2 ] && [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "MJCF has no joint" "$dir/err" ||
  fail "export-mjcf: stderr '$(cat "$dir/err")'"
[ ! -e "$dir/x.xml" ] || fail "export-mjcf wrote a file"
# The MuJoCo bridge refuses it too (or, in a build without it, says it is not built): exit 2.
"$whip" crosscheck $chain --node-joint direction --duration 1 2>"$dir/err"
[ $? -eq 2 ] && grep -q "MJCF has no joint\|MuJoCo support is not built" "$dir/err" ||
  fail "crosscheck: stderr '$(cat "$dir/err")'"
"$whip" info $chain --node-joint ball 2>"$dir/err"
[ $? -eq 2 ] && grep -q "expected hinge2 or direction" "$dir/err" || fail "--node-joint ball: '$(cat "$dir/err")'"
"$whip" modes $chain --node-joint direction --stiffness 0.2 --json >/dev/null || fail "modes: exit $?"
echo "direction-node CLI checks passed"
