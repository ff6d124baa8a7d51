#!/usr/bin/python3
"""The controlled step's instruction profile (issue 35; docs/performance.md).

Runs valgrind's callgrind on `whip_step_ratio profile KIND STEPS` (the step alone)
and on one `whip evaluate` of the thesis optimum (the step with the task's
observers), and prints instructions per step grouped by where they go.

Usage: scripts/step-profile.py [BUILD_DIR] [--whip EXE]   (default build/; --whip: another whip, e.g. main's)
"""
import os
import re
import subprocess
import sys
import tempfile

GROUPS = {
    "aba": r"whip::aba\(|aba_passes",
    "sin/cos": r"s_sin\.c|s_sincos\.c|fenv_private|__sin|__cos",
    "kinematics": r"forward_kinematics_prefix|update_joint_transforms_prefix|motion_axis",
    "tip observer": r"point_jacobian|TipSpeedMaximum|point_speed|tip_velocity",
    "state check": r"check_state",
    "controller": r"GravityCompensation|general_matrix_vector|ImpedanceController|ZeroTorqueTrajectory|min_jerk",
    "update": r"SemiImplicitEuler::do_step|input_power|step_raw|FixedStepIntegrator::advance_to|RunLoop::advance_to|"
              r"System::acceleration|IntegratorRun::run",
    "L* observers": r"TaskMinimum|point_position|ClosestApproach|GimbalWatch|ObserverPair",
    "balance": r"filled_energy|whip::energy|stage_energy|body_velocities|check_balance|RunLoop::stages",
}
EVALUATE = {
    "planar": ["evaluate", "--task", "planar", "--whip", "fitted", "--params=-1.367,0.015,1.571,0.054,0.81"],
    "spatial": ["evaluate", "--task", "spatial", "--whip", "fitted", "--params", "thesis", "--target-index", "1"],
}


def profile(command, steps):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cg.out")
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}"] + command,
                       check=True, capture_output=True)
        text = subprocess.run(["callgrind_annotate", "--threshold=100", out], check=True, capture_output=True,
                              text=True).stdout
    per = {k: 0 for k in GROUPS}
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+) \([ \d.]+%\)\s+(.*)", line)
        if not m or "PROGRAM TOTALS" in m.group(2):
            continue
        for k, pattern in GROUPS.items():
            if re.search(pattern, m.group(2)):
                per[k] += int(m.group(1).replace(",", ""))
                break
    return {k: round(v / steps) for k, v in per.items()}


def main():
    args = sys.argv[1:]
    whip = None
    if "--whip" in args:
        i = args.index("--whip")
        whip = args[i + 1]
        del args[i:i + 2]
    build = args[0] if args else "build"
    whip = whip or os.path.join(build, "whip")
    rows = {}
    for kind in ("planar", "spatial"):
        rows[f"{kind} step"] = profile([os.path.join(build, "whip_step_ratio"), "profile", kind, "30000"], 30000)
        rows[f"{kind} evaluate"] = profile([whip] + EVALUATE[kind], 30000)
    print("| instructions per step | " + " | ".join(rows) + " |")
    print("|---" * (len(rows) + 1) + "|")
    for k in GROUPS:
        print(f"| {k} | " + " | ".join(f"{r[k]:,}" for r in rows.values()) + " |")
    print("| sum | " + " | ".join(f"{sum(r.values()):,}" for r in rows.values()) + " |")


if __name__ == "__main__":
    main()
