#!/usr/bin/env python3
"""Re-optimise the fragile best-known entries in the converged task (issue 34): the five whose
thesis-setting L* relies on Euler's error at h = 1e-4 (CVODE moves them by more than 2 mm:
long single, long oscillation, T1 oscillation, T2 oscillation, T3 single). Each is polished by
BOBYQA (EVALS evaluations, default 200) from its stored thesis-setting optimum with
`whip optimize --accuracy converged`, and added to data/movements/best_known.json as an entry of
its own with "converged": true beside the thesis-setting one (both numbers stay in the table).
Then run scripts/verify-best-known.py for its verification columns.

Usage: scripts/results-converged.py [EVALS]   (WHIP_BUILD_DIR: the build folder, default build)"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from best_known_file import write_best_known  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "data", "movements", "best_known.json")
WHIP = os.path.join(ROOT, os.environ.get("WHIP_BUILD_DIR", "build"), "whip")
FRAGILE = [("planar", "long", 1, "single"), ("planar", "long", 1, "oscillation"), ("spatial", "fitted", 1, "oscillation"),
           ("spatial", "fitted", 2, "oscillation"), ("spatial", "fitted", 3, "single")]


def polish(e, evals):
    target = ["--target-index", str(e["target"])] if e["task"] == "spatial" else []
    cmd = [WHIP, "optimize", "--quiet", "--json", "--task", e["task"], "--whip", e["whip"], "--movement", e["movement"],
           *target, "--accuracy", "converged", "--algorithm", "bobyqa", "--evals",
           str(evals), "--x0=" + ",".join(repr(x) for x in e["params"])]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    return json.loads(p.stdout)


def main():
    evals = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    doc = json.load(open(DATA))
    rows = doc["results"]
    for key in FRAGILE:
        old = next(r for r in rows if (r["task"], r["whip"], r["target"], r["movement"]) == key and not r.get("converged"))
        run = polish(old, evals)
        new = {"task": old["task"], "whip": old["whip"], "target": old["target"], "movement": old["movement"],
               "params": run["params"], "L_star": run["L_star"], "evaluations": old["evaluations"] + run["evaluations"],
               "method": f"bobyqa {run['evaluations']} in the converged task from the thesis-setting optimum "
                         f"({old['method']})",
               "converged": True}
        rows[:] = [r for r in rows if not ((r["task"], r["whip"], r["target"], r["movement"]) == key and r.get("converged"))]
        rows.insert(rows.index(old) + 1, new)
        print(f"{key}: converged L* {run['L_star']:.6f} (the thesis-setting optimum: {old['L_star_converged']:.6f} "
              f"converged, {old['L_star']:.6f} thesis setting)", flush=True)
    write_best_known(DATA, doc)


if __name__ == "__main__":
    main()
