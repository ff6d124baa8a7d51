#!/usr/bin/python3
"""Why did a spatial optimisation's evaluations fail? (issue 15, docs/spatial-task.md "Direction nodes")

    scripts/classify-failures.py out/dir_t1 --target-index 1 --node-joint direction [--node-radius 0]

Reads RUN/evaluations.csv (as `whip optimize --out RUN` writes it; the single movement, 9
parameters) and re-evaluates every failed row (ok = 0) with `whip evaluate` and the given
task options. It reads the failure's time t_f and message, then runs the same movement to
t_f - 3 ms with a trajectory and reads the shoulder angle theta_2 there (J2, about -x). At
theta_2 = +-pi/2 the shoulder's J1 and J3 axes line up: the arm's own gimbal, which neither
node joint can remove. A failure is counted as the shoulder's when |pi/2 - |theta_2|| is
below --gimbal (default 0.1 rad) at that time, else as "other".

Prints one line per failed evaluation and a summary line. Exit 0 when every failure was
reproduced, 1 when one was not (the re-evaluation succeeded), 2 on bad input.
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile


def rows_of(path):
    with open(path) as f:
        return list(csv.reader(line for line in f if not line.startswith("#")))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", help="the optimize --out folder (holds evaluations.csv)")
    p.add_argument("--target-index", required=True, choices=["1", "2", "3"])
    p.add_argument("--node-joint", default="hinge2", choices=["hinge2", "direction"])
    p.add_argument("--node-radius", help="as whip's --node-radius (default: whip's)")
    p.add_argument("--gimbal", type=float, default=0.1, help="rad from +-pi/2 counted as the shoulder's (default 0.1)")
    p.add_argument("--whip", default=os.environ.get("WHIP", "build/whip"), help="the whip binary (default build/whip)")
    a = p.parse_args()
    log = os.path.join(a.run, "evaluations.csv")
    if not os.path.isfile(log):
        print(f"classify-failures: {log}: no such file: expected an optimize --out folder", file=sys.stderr)
        return 2
    rows = rows_of(log)
    header = rows[0]
    if "ok" not in header or len(header) < 11:
        print(f"classify-failures: {log}: no 'ok' column: expected whip optimize's evaluation log", file=sys.stderr)
        return 2
    ok = header.index("ok")
    base = [a.whip, "evaluate", "--task", "spatial", "--target-index", a.target_index, "--node-joint", a.node_joint]
    if a.node_radius is not None:
        base += ["--node-radius", a.node_radius]
    counts = {"shoulder": 0, "other": 0, "not reproduced": 0}
    with tempfile.TemporaryDirectory() as tmp:
        trajectory = os.path.join(tmp, "t.csv")
        for r in rows[1:]:
            if r[ok] != "0":
                continue
            cmd = base + ["--params=" + ",".join(r[1:10])]
            e = subprocess.run(cmd, capture_output=True, text=True)
            m = re.search(r"at t = ([0-9.]+) s: (.*)", e.stderr)
            if e.returncode == 0 or not m:
                counts["not reproduced"] += 1
                print(f"{r[0]:>5} not reproduced: exit {e.returncode} {e.stderr.strip()[:120]}")
                continue
            t_f, why = float(m.group(1)), m.group(2).strip()
            subprocess.run(cmd + ["--duration", f"{max(t_f - 0.003, 0.001):.4f}", "--out", trajectory,
                                  "--sample-rate", "1000"], capture_output=True, text=True)
            theta_2 = math.nan
            if os.path.isfile(trajectory):
                t = rows_of(trajectory)
                theta_2 = float(t[-1][t[0].index("theta_2")])
                os.remove(trajectory)
            off = abs(math.pi / 2 - abs(theta_2))
            kind = "shoulder" if off < a.gimbal else "other"
            counts[kind] += 1
            print(f"{r[0]:>5} t_f = {t_f:.4f} s  theta_2(t_f - 3 ms) = {theta_2:+.4f}  |pi/2 - |theta_2|| = {off:.4f}"
                  f"  {kind}: {why[:100]}")
    print(f"failed evaluations: {sum(counts.values())}: shoulder gimbal {counts['shoulder']}, other {counts['other']}, "
          f"not reproduced {counts['not reproduced']}")
    return 1 if counts["not reproduced"] else 0


if __name__ == "__main__":
    sys.exit(main())
