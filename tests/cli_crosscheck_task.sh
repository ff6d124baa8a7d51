#!/bin/sh
# The MuJoCo cross-check of the planar task (label mujoco): exit 0 and, in its
# JSON, the acceptance bounds themselves checked here (not only the verdict):
# qacc and M relative errors <= 1e-9, tip at 1 s <= 1e-6 m, with the default
# bounds in force. Usage: cli_crosscheck_task.sh WHIP
whip=$1
out=$("$whip" crosscheck --task planar --whip short --duration 1 --states 10 --repeats 1 --timing-steps 200 --json)
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: crosscheck --task planar: exit $rc, expected 0"; exit 1; }
printf '%s' "$out" | python3 -c '
import json, sys
j = json.load(sys.stdin)
a = j["acceptance"]
checks = [("tolerance", a["tolerance"] == 1e-9), ("tip_tolerance", a["tip_tolerance"] == 1e-6),
          ("qacc_max_rel_err", j["qacc_max_rel_err"] <= 1e-9),
          ("mass_matrix_max_rel_err", j["mass_matrix_max_rel_err"] <= 1e-9),
          ("tip_diff_1s_m", j["tip_diff_1s_m"] <= 1e-6), ("verdicts", a["qacc_and_M"] and a["tip_1s"])]
bad = [name for name, ok in checks if not ok]
print("qacc %.3g, M %.3g, tip at 1 s %.3g m" % (j["qacc_max_rel_err"], j["mass_matrix_max_rel_err"], j["tip_diff_1s_m"]))
sys.exit("FAIL: " + ", ".join(bad) if bad else 0)'
