#!/usr/bin/env python3
"""The robust objective's effect (issue 34, item 4; docs/results.md): the fitted (planar), short
(planar) and spatial T1 best-known single movements, each polished by BOBYQA (EVALS evaluations,
default 150) from its stored optimum with `whip optimize --robust mean` (16 motor-noise draws of
sigma = 0.01 rad on every angle and 0.01 s on D, T = 1.6 s as the motor-noise study). For the
stored optimum and the robust one it prints: the thesis-setting L* (T = 3 s), the robust mean over
the 16 draws, P(L* < 0.032 m) over 2,000 fresh motor-noise draws (`whip sweep`, seed 7, the
motor-noise study's streams, not the optimiser's), and L* with node spheres of r = 0.02 m. The
JSON of every figure goes to OUT/robust.json (default out/robust).

Usage: scripts/results-robust.py [EVALS [OUT]]   (WHIP_BUILD_DIR: the build folder, default build)"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "data", "movements", "best_known.json")
WHIP = os.path.join(ROOT, os.environ.get("WHIP_BUILD_DIR", "build"), "whip")
CASES = [("planar", "fitted", 1), ("planar", "short", 1), ("spatial", "fitted", 1)]
ROBUST = ["--robust", "mean", "--robust-draws", "16", "--robust-noise", "0.01", "--robust-noise-duration", "0.01"]


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    return p.stdout


def task_args(task, whip, target):
    return ["--task", task, "--whip", whip] + (["--target-index", str(target)] if task == "spatial" else [])


def params_arg(params):
    return "--params=" + ",".join(repr(x) for x in params)


def evaluate(task, whip, target, params, extra=()):
    out = run([WHIP, "evaluate", "--quiet", "--json", *task_args(task, whip, target), params_arg(params), *extra])
    return json.loads(out)["L_star"]


def p_hit(task, whip, target, params, folder):
    spec = {"description": "motor noise around one movement (scripts/results-robust.py)",
            "task": {"task": task, "whip": whip, "duration": 1.6, **({"target_index": target} if task == "spatial" else {})},
            "point": "evaluate", "base": params, "seed": 7, "sample": {"kind": "grid"},
            "parameters": [{"name": "noise", "from": 0.01, "to": 0.01, "count": 1},
                           {"name": "noise_duration", "from": 0.01, "to": 0.01, "count": 1},
                           {"name": "draw", "from": 1, "to": 2000, "count": 2000}]}
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "spec.json"), "w") as f:
        json.dump(spec, f, indent=2)
    run([WHIP, "sweep", os.path.join(folder, "spec.json"), "--out", os.path.join(folder, "sweep"), "--threads", "2",
         "--quiet", "--resume"])
    with open(os.path.join(folder, "sweep", "table.json")) as f:
        rows = json.load(f)["rows"]
    hits = sum(1 for r in rows if r["ok"] and r["L_star"] < 0.032)
    return hits / len(rows), len(rows)


def robust_mean(task, whip, target, params):
    out = run([WHIP, "optimize", "--quiet", "--json", *task_args(task, whip, target), "--duration", "1.6", *ROBUST,
               "--algorithm", "bobyqa", "--evals", "1", "--x0=" + ",".join(repr(x) for x in params)])
    return json.loads(out)["robust"]["value"]


def figures(task, whip, target, params, folder):
    hit, draws = p_hit(task, whip, target, params, folder)
    return {"params": params, "L_star": evaluate(task, whip, target, params),
            "robust_mean": robust_mean(task, whip, target, params), "p_hit": hit, "draws": draws,
            "L_star_r002": evaluate(task, whip, target, params, ["--node-radius", "0.02"])}


def main():
    evals = int(sys.argv[1]) if len(sys.argv) > 1 else 150
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "out", "robust")
    rows = json.load(open(DATA))["results"]
    report = []
    for task, whip, target in CASES:
        base = next(r for r in rows if (r["task"], r["whip"], r["target"], r["movement"]) == (task, whip, target, "single")
                    and not r.get("converged"))
        name = f"{task}_{whip}_T{target}"
        opt = json.loads(run([WHIP, "optimize", "--quiet", "--json", *task_args(task, whip, target), "--duration", "1.6",
                              *ROBUST, "--algorithm", "bobyqa", "--evals", str(evals),
                              "--x0=" + ",".join(repr(x) for x in base["params"])]))
        row = {"case": name, "evaluations": opt["evaluations"],
               "nominal": figures(task, whip, target, base["params"], os.path.join(out, name, "nominal")),
               "robust": figures(task, whip, target, opt["params"], os.path.join(out, name, "robust"))}
        report.append(row)
        for k in ("nominal", "robust"):
            f = row[k]
            print(f"{name} {k}: L* {f['L_star']:.6f}  robust mean {f['robust_mean']:.6f}  P(hit) {f['p_hit']:.3f} "
                  f"({f['draws']} draws)  L* r=0.02 {f['L_star_r002']:.6f}", flush=True)
    with open(os.path.join(out, "robust.json"), "w") as f:
        json.dump(report, f, indent=2)


if __name__ == "__main__":
    main()
