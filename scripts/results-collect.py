#!/usr/bin/env python3
"""Copy the best points of out/results-equal/*/run.json (scripts/results-runs.sh) and
out/results/*/run.json (scripts/results-polish.sh) into
data/movements/best_known.json, keeping for each task x movement family the
lower L* of the stored and the new one, and record its L* at h/2
(whip evaluate --dt 5e-5). Usage: scripts/results-collect.py [RUN_DIR ...]"""
import glob
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from best_known_file import write_best_known  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "data", "movements", "best_known.json")
WHIP = os.path.join(ROOT, os.environ.get("WHIP_BUILD_DIR", "build"), "whip")
ORDER = ["short", "medium", "long", "fitted", "t1", "t2", "t3", "t4", "t5", "t6"]
FAMILIES = ["single", "two", "oscillation"]


def task_of(name):
    if name.startswith("t") and name[1:].isdigit():
        return {"task": "spatial", "whip": "fitted", "target": int(name[1:])}
    return {"task": "planar", "whip": name, "target": 1}


def key(e):
    name = f"t{e['target']}" if e["task"] == "spatial" else e["whip"]
    return (ORDER.index(name), FAMILIES.index(e["movement"]))


def task_args(e):
    a = ["--task", e["task"], "--whip", e["whip"], "--movement", e["movement"]]
    if e["task"] == "spatial":
        a += ["--target-index", str(e["target"])]
    return a


def evaluate(e, dt=None):
    cmd = [WHIP, "evaluate", *task_args(e), "--params=" + ",".join(repr(x) for x in e["params"]), "--json"]
    if dt:
        cmd += ["--dt", repr(dt)]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def main():
    doc = json.load(open(DATA))
    best = {(r["task"], r["whip"], r["target"], r["movement"]): r for r in doc["results"]}
    dirs = sys.argv[1:] or sorted(glob.glob(os.path.join(ROOT, "out", "results-equal", "*")) +
                                glob.glob(os.path.join(ROOT, "out", "results", "*")))
    for d in dirs:
        path = os.path.join(d, "run.json")
        if not os.path.exists(path):
            continue
        run = json.load(open(path))
        if "movement" not in run:
            continue
        # NAME_FAMILY, NAME a task (short, medium, long, fitted, t1..t3), maybe with a run number
        name = re.match(r"(short|medium|long|fitted|t[123])", os.path.basename(os.path.normpath(d))).group(1)
        e = dict(task_of(name), movement=run["movement"])
        k = (e["task"], e["whip"], e["target"], e["movement"])
        if k in best and best[k]["L_star"] <= run["L_star"]:
            continue
        e["params"] = run["params"]
        e["L_star"] = run["L_star"]
        e["evaluations"] = run["evaluations"]
        polish = run.get("polish") or {}
        e["method"] = f"{run['algorithm']} {run['global_evaluations']}" + (
            f" + {polish['algorithm']} {run['polish_evaluations']} ({len(polish['starts'])} start(s))" if polish else "")
        note = os.path.join(d, "note.json")  # a polish from another run's point: its evaluations and how
        if os.path.exists(note):
            n = json.load(open(note))
            e["evaluations"] += n.get("extra_evaluations", 0)
            e["method"] = n.get("method", e["method"])
        full = evaluate(e)
        if abs(full["L_star"] - e["L_star"]) > 1e-12:
            sys.exit(f"{d}: rerun L* {full['L_star']} differs from the run's {e['L_star']}")
        e["L_star_continuous"] = full["L_star_continuous"]
        e["L_star_half_step"] = evaluate(e, 5e-5)["L_star"]
        best[k] = e
        print(f"{name} {e['movement']}: L* = {e['L_star']:.6f} ({e['evaluations']} evaluations)")
    doc["results"] = sorted(best.values(), key=key)
    write_best_known(DATA, doc)


if __name__ == "__main__":
    main()
