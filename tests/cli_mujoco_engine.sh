#!/bin/sh
# Issue 34, acceptance 4 (ctest cli_mujoco_engine, MuJoCo builds): `whip evaluate --engine mujoco` runs the
# authors' N15 file as it is (contacts on) at the thesis's medium optimum (table 7.3). Independent evidence:
# issue 34 measured 0.0629 m with MuJoCo 2.2.2 on that file (we get 0.062830, 0.07 mm from it; the thesis
# prints 0.048 for its own run); without contacts the same run gives 0.120276 (MuJoCo and our engine agree
# to 1e-15 there, whip crosscheck), so contacts change L* by 57 mm. The 1e-9 check against 0.0628298324551771
# is a regression lock on the bridge's own output (MuJoCo 2.2.2 is deterministic).
# Usage: cli_mujoco_engine.sh WHIP DATA_DIR
set -eu
whip=$1
data=$2
params=-1.447,0.368,1.562,0.121,0.833
out=$("$whip" evaluate --quiet --task planar --model "$data/1_2D_model_w_N15.xml" --engine mujoco --params "$params" --json)
echo "$out"
echo "$out" | /usr/bin/python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j["engine"] == "mujoco" and j["contacts"], j
assert j["contacts_max"] > 0, "no contact at any step: contacts are not on"
assert abs(j["L_star"] - 0.0629) < 1e-4, "L* %.7f, expected 0.0629 (issue 34)" % j["L_star"]
assert abs(j["L_star"] - 0.0628298324551771) < 1e-9, "L* %.16g: the regression lock moved" % j["L_star"]
print("L* = %.7f m with contacts (issue 34: 0.0629)" % j["L_star"])'
# Bad input: --engine mujoco needs an MJCF --model, takes no overrides, and no --accuracy converged (exit 2).
for args in "--whip medium" "--model $data/1_2D_model_w_N15.xml --node-radius 0" \
            "--model $data/1_2D_model_w_N15.xml --accuracy converged"; do
  set +e
  # shellcheck disable=SC2086
  "$whip" evaluate --quiet --task planar $args --engine mujoco --params "$params" 2>/dev/null
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "FAIL: $args --engine mujoco: exit $rc, expected 2"; exit 1; }
done
set +e
"$whip" evaluate --quiet --task planar --whip medium --engine bullet --params "$params" 2>/dev/null
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "FAIL: --engine bullet: exit $rc, expected 2"; exit 1; }
# `whip optimize --engine mujoco`: the optimiser minimises MuJoCo's L* on the file; its best point,
# re-evaluated by `whip evaluate --engine mujoco`, gives the same L* to the last bit, and the dropped-contacts
# warning of our own import is not printed (MuJoCo keeps the contacts).
opt=$("$whip" optimize --task planar --model "$data/1_2D_model_w_N10.xml" --engine mujoco --evals 3 --quiet --json \
  2> "${TMPDIR:-/tmp}/cli_mujoco_engine.err.$$")
if grep -q "contacts dropped" "${TMPDIR:-/tmp}/cli_mujoco_engine.err.$$"; then
  echo "FAIL: optimize --engine mujoco warns that contacts are dropped"; exit 1
fi
rm -f "${TMPDIR:-/tmp}/cli_mujoco_engine.err.$$"
best=$(echo "$opt" | /usr/bin/python3 -c 'import json,sys; j=json.load(sys.stdin); assert j["engine"]=="mujoco", j; print(",".join(repr(x) for x in j["params"]), j["L_star"])')
again=$("$whip" evaluate --quiet --task planar --model "$data/1_2D_model_w_N10.xml" --engine mujoco \
  --params="${best% *}" --json)
echo "$again" | /usr/bin/python3 -c '
import json, sys
j = json.load(sys.stdin)
assert repr(j["L_star"]) == sys.argv[1], (j["L_star"], sys.argv[1])
print("optimize --engine mujoco: best L* %s, re-evaluated %r" % (sys.argv[1], j["L_star"]))' "${best#* }"
for args in "--robust mean" "--objective tip-speed" "--strict"; do
  set +e
  # shellcheck disable=SC2086
  "$whip" optimize --quiet --task planar --model "$data/1_2D_model_w_N10.xml" --engine mujoco --evals 3 $args \
    2>/dev/null >/dev/null
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || { echo "FAIL: optimize --engine mujoco $args: exit $rc, expected 2"; exit 1; }
done
# The movements optimised through the bridge (data/movements/mujoco_contacts.json, docs/results.md): each
# re-evaluated by MuJoCo with contacts to 1e-9 m (a regression lock on the bridge's output); independent
# evidence beside it: the thesis optimum on the same file gives more (0.0331, 0.0628, 0.1787 m).
/usr/bin/python3 - "$whip" "$data/../../data/movements/mujoco_contacts.json" "$data" <<'PY'
import json, os, subprocess, sys
whip, table, data = sys.argv[1:4]
for e in json.load(open(table))["results"]:
    model = os.path.join(data, os.path.basename(e["model"]))
    cmd = [whip, "evaluate", "--quiet", "--json", "--task", "planar", "--model", model, "--engine", "mujoco",
           "--params=" + ",".join(repr(x) for x in e["params"])]
    j = json.loads(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
    assert abs(j["L_star"] - e["L_star_mujoco_contacts"]) < 1e-9, (e["whip"], j["L_star"], e["L_star_mujoco_contacts"])
    print("%s: %.6f m with contacts, as stored" % (e["whip"], j["L_star"]))
PY
echo "cli_mujoco_engine: ok"
