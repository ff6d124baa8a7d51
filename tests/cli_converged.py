#!/usr/bin/python3
"""Issue 34, acceptance 1 (ctest cli_converged): on every entry of
data/movements/best_known.json, `whip evaluate --accuracy converged` agrees with
CVODE (--integrator cvode --rtol 1e-10 --atol 1e-12, closest approach between its
outputs) within 0.05 mm; an entry tagged converged also agrees with RK4 at
h = 1e-5 (closest approach between steps) within 0.05 mm (acceptance 3). All are run here;
nothing is compared with a stored number. Also: --accuracy converged refuses --integrator and --dt (exit 2).

Usage: cli_converged.py WHIP DATA_JSON"""
import json
import subprocess
import sys

TOLERANCE = 5e-5  # m


def evaluate(whip, e, *extra):
    target = ["--target-index", str(e["target"])] if e["task"] == "spatial" else []
    cmd = [whip, "evaluate", "--quiet", "--json", "--task", e["task"], "--whip", e["whip"], "--movement",
           e["movement"], *target, "--params=" + ",".join(repr(x) for x in e["params"]), *extra]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL {' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    return json.loads(p.stdout)


def main():
    whip, data = sys.argv[1], sys.argv[2]
    entries = json.load(open(data))["results"]
    worst, failures = 0.0, []
    for e in entries:
        c = evaluate(whip, e, "--accuracy", "converged")
        ref = evaluate(whip, e, "--integrator", "cvode", "--rtol", "1e-10", "--atol", "1e-12")["L_star_continuous"]
        diff = abs(c["L_star"] - ref)
        worst = max(worst, diff)
        label = f"{e['task']} {e['whip']} T{e['target']} {e['movement']}"
        print(f"{label}: converged {c['L_star']:.7f} ({c['integrator']} at dt {c['dt']:g}), cvode {ref:.7f}, "
              f"diff {diff * 1e3:.5f} mm")
        # the table 7.1 whips' dampers are not stiff (RK4), the fitted whip's are (IMEX), at 5e-4 s both
        expected = "imex" if e["whip"] == "fitted" else "rk4"
        if c["accuracy"] != "converged" or c["integrator"] != expected or c["dt"] != 5e-4:
            failures.append(f"{label}: reported accuracy {c['accuracy']}, integrator {c['integrator']}")
        if not diff <= TOLERANCE:
            failures.append(f"{label}: |converged - cvode| = {diff * 1e3:.4f} mm > 0.05 mm")
        if e.get("converged"):  # acceptance 3: an entry found in the converged task, against RK4 at h = 1e-5 too
            fine = evaluate(whip, e, "--integrator", "rk4", "--dt", "1e-5")["L_star_continuous"]
            print(f"  tagged converged: RK4 at 1e-5 {fine:.7f}, diff {(fine - c['L_star']) * 1e3:+.5f} mm")
            if not abs(fine - c["L_star"]) <= TOLERANCE:
                failures.append(f"{label}: |converged - RK4 at 1e-5| = {abs(fine - c['L_star']) * 1e3:.4f} mm > 0.05 mm")
    e = entries[0]
    for extra in (["--integrator", "cvode"], ["--dt", "1e-5"], ["--accuracy", "exact"]):
        cmd = [whip, "evaluate", "--quiet", "--whip", e["whip"], "--params=" + ",".join(map(repr, e["params"])),
               *(["--accuracy", "converged"] if extra[0] != "--accuracy" else []), *extra]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 2 or len(p.stderr.strip().splitlines()) != 1:
            failures.append(f"{' '.join(extra)}: exit {p.returncode} (expected 2, one line): {p.stderr.strip()}")
    print(f"max |converged - cvode| over {len(entries)} entries: {worst * 1e3:.5f} mm")
    if failures:
        sys.exit("FAIL\n" + "\n".join(failures))


if __name__ == "__main__":
    main()
