#!/usr/bin/python3
"""The authors' later targets at the command line (issue 38; ctest cli_authors).

1. `evaluate --task spatial --target-index K --params authors --node-radius 0.02` equals the `--model`
   import of the authors' file for K = 4, 5, 6 to 1e-12 m, and T4 gives MuJoCo 2.2.2's 0.04983 m
   (the issue's independent number, on their file);
2. `--objective hit` on T4's movement reports a hit within 0.05 m; `--stiffness-matrix symmetric`
   changes L*;
3. `sensitivity` on a capped budget writes the table and the figure, and direct evaluations at one
   interval's edges agree: the last hitting value hits, the first missing one misses; 1 and 2
   threads write the same table;
4. bad input (target index 7, an unknown stiffness matrix, --vary of no parameter, --step 0, ...) exits 2
   with one line and writes nothing.

Usage: cli_authors.py WHIP DATA_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

whip, data = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
failures = []


def run(*args, cwd=None):
    p = subprocess.run([whip, *args], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def evaluate(*args):
    rc, out, err = run("evaluate", "--task", "spatial", "--json", *args)
    if rc != 0:
        raise SystemExit(f"FAIL: evaluate {' '.join(args)}: exit {rc}: {err.strip()}")
    return json.loads(out)


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


for k in (4, 5, 6):
    built_in = evaluate("--target-index", str(k), "--params", "authors", "--node-radius", "0.02")
    params = ",".join(repr(x) for x in built_in["params"])
    imported = evaluate("--model", os.path.join(data, f"3D_model_w_whip_T{k}.xml"), f"--params={params}")
    check(abs(built_in["L_star"] - imported["L_star"]) <= 1e-12 and built_in["target"] == imported["target"],
          f"T{k}: built-in L* {built_in['L_star']!r} = --model import {imported['L_star']!r} to 1e-12 m")
    if k == 4:
        check(abs(built_in["L_star"] - 0.04983) <= 5e-6, f"T4: L* {built_in['L_star']:.6f} = MuJoCo's 0.04983 m")

hit = evaluate("--target-index", "4", "--params", "authors", "--node-radius", "0.02", "--objective", "hit")
check(hit["hit"] is True and hit["hit_distance"] <= 0.05 and hit["hit_criterion"] == {"nodes": 15, "radius": 0.05},
      f"T4 --objective hit: hit at {hit['hit_distance']:.6f} m (node {hit['hit_node']})")
sym = evaluate("--target-index", "4", "--params", "authors", "--node-radius", "0.02", "--stiffness-matrix", "symmetric")
check(abs(sym["L_star"] - hit["L_star"]) > 1e-6, f"T4 --stiffness-matrix symmetric: L* {sym['L_star']:.6f} differs")

with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "sens")
    rc, stdout, err = run("sensitivity", "--target-index", "4", "--params", "authors", "--node-radius", "0.02",
                          "--vary", "phi_4f", "--step", "0.01", "--max-steps", "8", "--threads", "2",
                          "--out", out, "--json", "--quiet")
    check(rc == 0, f"sensitivity: exit {rc} {err.strip()}")
    if rc == 0:
        j = json.loads(stdout)
        with open(os.path.join(out, "sensitivity.csv")) as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        check(len(rows) == 1 and rows[0]["parameter"] == "phi_4f", "sensitivity.csv: one row, phi_4f")
        check(os.path.getsize(os.path.join(out, "sensitivity.png")) > 1000, "sensitivity.png written")
        row = rows[0]
        params = hit["params"]
        for side in ("lower", "upper"):
            edge = list(params)
            edge[7] = float(row[side])
            e = evaluate("--target-index", "4", "--node-radius", "0.02", "--objective", "hit",
                         "--params=" + ",".join(repr(x) for x in edge))
            check(e["hit"] is True, f"{side} edge phi_4f = {edge[7]!r}: hits ({e['hit_distance']:.6f} m)")
            if row[f"{side}_miss"]:
                edge[7] = float(row[f"{side}_miss"])
                e = evaluate("--target-index", "4", "--node-radius", "0.02", "--objective", "hit",
                             "--params=" + ",".join(repr(x) for x in edge))
                check(e["hit"] is False, f"{side} first miss phi_4f = {edge[7]!r}: misses ({e['hit_distance']:.6f} m)")
        check(j["rows"][0]["lower"] == float(row["lower"]), "JSON and CSV agree")
        out1 = os.path.join(tmp, "sens1")
        rc, _, err = run("sensitivity", "--target-index", "4", "--params", "authors", "--node-radius", "0.02",
                         "--vary", "phi_4f", "--step", "0.01", "--max-steps", "8", "--threads", "1",
                         "--out", out1, "--no-plot", "--quiet")
        same = rc == 0 and open(os.path.join(out1, "sensitivity.csv")).read() == open(os.path.join(out, "sensitivity.csv")).read()
        check(same, "sensitivity.csv: the same bytes on 1 and 2 threads")

for args, fragment in ((["evaluate", "--task", "spatial", "--target-index", "7", "--params", "authors"], "--target-index 7"),
                       (["evaluate", "--task", "spatial", "--params", "authors", "--stiffness-matrix", "sym"],
                        "stiffness matrix 'sym'"),
                       (["evaluate", "--task", "planar", "--params", "authors"], "expected --task spatial"),
                       (["sensitivity", "--params", "authors", "--target-index", "4", "--vary", "phi_9f", "--no-plot"],
                        "--vary 'phi_9f'"),
                       (["sensitivity", "--params", "authors", "--target-index", "4", "--no-plot", "--step", "0"],
                        "--step 0"),
                       (["sensitivity", "--params", "authors", "--target-index", "4", "--no-plot", "--max-steps", "0"],
                        "--max-steps 0"),
                       (["evaluate", "--task", "spatial", "--params", "authors", "--objective", "hitt"], "objective 'hitt'")):
    with tempfile.TemporaryDirectory() as cwd:  # bad input leaves no output behind (not even out/sensitivity)
        rc, out, err = run(*args, cwd=cwd)
        left = os.listdir(cwd)
    check(rc == 2 and len(err.strip().splitlines()) == 1 and fragment in err and not left,
          f"{' '.join(args[:1] + args[-2:])}: exit 2, '{fragment}', nothing written {left}")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
print("authors' targets CLI checks passed")
