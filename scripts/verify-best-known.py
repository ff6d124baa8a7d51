#!/usr/bin/env python3
"""Recompute the verification columns of data/movements/best_known.json with the
CLI (issue 34), so that none is typed by hand:

  L_star_cvode            closest approach between outputs, CVODE rtol 1e-10, atol 1e-12
                          (whip evaluate --integrator cvode --rtol 1e-10 --atol 1e-12: L_star_continuous)
  L_star_converged        whip evaluate --accuracy converged (RK4, closest approach in continuous time)
  L_star_r001, _r002      planar only: node spheres r = 0.01 m and 0.02 m (0.02: the authors' planar
                          radius; whip evaluate --node-radius R, in the entry's own task)
  L_star_mujoco_contacts  whip evaluate --engine mujoco --model FILE: MuJoCo on the authors' MJCF file as it
                          is, contacts on (tests/data; for T4-T6 a copy with their rgba commas made spaces)
  converged               kept when present, else false (true only for an entry found in the converged task)

Usage: scripts/verify-best-known.py [--columns cvode,converged,r001,r002,mujoco] [--dry-run]
(WHIP_BUILD_DIR: the build folder, default build; the MuJoCo column needs a MuJoCo build.)"""
import argparse
import atexit
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from best_known_file import write_best_known  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "data", "movements", "best_known.json")
WHIP = os.path.join(ROOT, os.environ.get("WHIP_BUILD_DIR", "build"), "whip")
PLANAR_FILES = {"short": "1_2D_model_w_N10.xml", "medium": "1_2D_model_w_N15.xml", "long": "1_2D_model_w_N20.xml",
                "fitted": "1_2D_model_w_N25.xml"}
# T4-T6: the authors' later files. MuJoCo 2.2.2 refuses T4's and T6's as they are (their target's rgba is
# written with commas); a colour changes no physics, so MuJoCo gets a copy with those commas made spaces and
# nothing else changed, as tests/mujoco/test_authors_files.cpp does.
SPATIAL_FILES = {1: "1_3D_model_w_N25_T1.xml", 2: "1_3D_model_w_N25_T2.xml", 3: "1_3D_model_w_N25_T3.xml",
                 4: "3D_model_w_whip_T4.xml", 5: "3D_model_w_whip_T5.xml", 6: "3D_model_w_whip_T6.xml"}
COPIES = tempfile.mkdtemp(prefix="whip-verify-")
atexit.register(shutil.rmtree, COPIES, True)


def task_args(e):
    a = ["--task", e["task"], "--movement", e["movement"]]
    if e["task"] == "spatial":
        a += ["--target-index", str(e["target"])]
    return a


def evaluate(e, *extra, model=None):
    base = ["--model", model] if model else ["--whip", e["whip"]]
    cmd = [WHIP, "evaluate", "--quiet", *task_args(e), *base, "--params=" + ",".join(repr(x) for x in e["params"]),
           "--json", *extra]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    return json.loads(p.stdout)


def mujoco_file(e):
    name = PLANAR_FILES.get(e["whip"]) if e["task"] == "planar" else SPATIAL_FILES.get(e["target"])
    if not name:
        return None
    path = os.path.join(ROOT, "tests", "data", name)
    text = open(path).read()
    fixed = re.sub(r'rgba="([^"]*)"', lambda m: 'rgba="%s"' % m.group(1).replace(",", " "), text)
    if fixed == text:
        return path
    copy = os.path.join(COPIES, name)
    with open(copy, "w") as f:
        f.write(fixed)
    return copy


def verify(e, columns):
    if "cvode" in columns:
        e["L_star_cvode"] = evaluate(e, "--integrator", "cvode", "--rtol", "1e-10", "--atol", "1e-12")["L_star_continuous"]
    if "converged" in columns:
        e["L_star_converged"] = evaluate(e, "--accuracy", "converged")["L_star"]
    accuracy = ["--accuracy", "converged"] if e.get("converged") else []  # the entry's own task
    for r, column in (("0.01", "r001"), ("0.02", "r002")):
        if column in columns and e["task"] == "planar":
            e[f"L_star_{column}"] = evaluate(e, "--node-radius", r, *accuracy)["L_star"]
    if "mujoco" in columns:
        f = mujoco_file(e)
        e["L_star_mujoco_contacts"] = evaluate(e, "--engine", "mujoco", model=f)["L_star"] if f else None
    e.setdefault("converged", False)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--columns", default="cvode,converged,r001,r002,mujoco")
    ap.add_argument("--dry-run", action="store_true", help="print, do not write the file")
    a = ap.parse_args()
    columns = set(a.columns.split(","))
    doc = json.load(open(DATA))
    for e in doc["results"]:
        verify(e, columns)
        label = e["whip"] if e["task"] == "planar" else f"T{e['target']}"
        print(f"{e['task']} {label} {e['movement']}: " + ", ".join(
            f"{k} {e[k]:.6f}" for k in ("L_star", "L_star_cvode", "L_star_converged", "L_star_r001", "L_star_r002",
                                         "L_star_mujoco_contacts") if e.get(k) is not None), flush=True)
    if a.dry_run:
        return
    write_best_known(DATA, doc)


if __name__ == "__main__":
    main()
