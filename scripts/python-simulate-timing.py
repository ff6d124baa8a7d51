#!/usr/bin/python3
# Usage: RUNS=21 PYTHONPATH=build/python /usr/bin/python3 scripts/python-simulate-timing.py build/whip
# Acceptance 3: Python simulate of the fitted whip for 3 s vs `whip simulate`, alternated in one sitting.
import json, os, statistics, subprocess, sys, time
import numpy as np
import whip
exe = sys.argv[1]
model = whip.Model.preset("fitted")
q0 = np.zeros(model.nv); q0[0] = 0.3
cli_proc, cli_sim, py_call, py_sim = [], [], [], []
for _ in range(int(os.environ.get("RUNS", "7"))):
    t0 = time.perf_counter()
    out = subprocess.run([exe, "simulate", "--whip", "fitted", "--angle", "0.3", "--duration", "3", "--json"],
                         check=True, capture_output=True, text=True).stdout
    cli_proc.append(time.perf_counter() - t0); cli_sim.append(json.loads(out)["wall_s"])
    t0 = time.perf_counter()
    r = whip.simulate(model, q0, duration=3.0)
    py_call.append(time.perf_counter() - t0); py_sim.append(r["wall_s"])
ref = json.loads(out)
assert ref["steps"] == r["steps"] and abs(ref["E_end"] - r["energies"][-1, 3]) < 1e-12
med = statistics.median
print(f"CLI  process {med(cli_proc):.4f} s, simulator {med(cli_sim):.4f} s  (runs: {[round(x,4) for x in cli_proc]})")
print(f"Py   call    {med(py_call):.4f} s, simulator {med(py_sim):.4f} s  (runs: {[round(x,4) for x in py_call]})")
print(f"ratio Python call / CLI process {med(py_call)/med(cli_proc):.3f}; simulator-only {med(py_sim)/med(cli_sim):.3f}")
