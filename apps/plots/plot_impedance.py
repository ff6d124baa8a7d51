#!/usr/bin/python3
"""The impedance-matching study (issue 19, docs/studies.md), from the tables of
`whip sweep data/sweeps/impedance_<task>_<rule>.json --out out/studies/impedance_<task>_<rule>`.

    /usr/bin/python3 apps/plots/plot_impedance.py out/studies --out out/impedance.png --json out/impedance.json

Reads <dir>/impedance_{fitted,t1}_{proportional,constant_ratio}/table.csv where present
(columns index, stiffness_scale, L_star, t_star, L_star_continuous, ok, evaluations,
failed_evaluations, best_<parameter>..., wall_s): one optimisation per arm-stiffness
scale c (K -> c K; B -> c B for the proportional rule, sqrt(c) B for the constant
damping ratio). Prints L*(c) per table and the minimum (c and L*; "interior" when it is
not at an end of the range); with --json FILE, writes them there. The figure: L*(c) on
log c, one panel per task, both damping rules, the minimum of each marked, and the
thesis's c = 1 as a dotted line, with the best-known L* at c = 1 (data/movements/best_known.json,
found with many more evaluations) as a black cross: the gap is the optimiser's error at
the study's budget. A failed optimisation (ok = 0) is left out of the line.
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from whip_trajectory import save_figure  # noqa: E402

TASKS = [("fitted", "planar, fitted whip"), ("t1", "spatial, target 1")]
BEST_KNOWN = {"fitted": ("planar", 1), "t1": ("spatial", 1)}  # (task, target) of the fitted whip's single movement
RULES = [("proportional", r"B $\propto$ c (thesis: B = 0.1 K / 0.05 K)", "o-"),
         ("constant_ratio", r"B $\propto \sqrt{c}$ (constant damping ratio)", "s--")]


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    c = [float(r["stiffness_scale"]) for r in rows]
    L = [float(r["L_star"]) if r["ok"] == "1" else math.nan for r in rows]
    t = [float(r["t_star"]) if r["ok"] == "1" else math.nan for r in rows]
    evals = [int(r["evaluations"]) for r in rows]
    wall = sum(float(r["wall_s"]) for r in rows)
    return {"c": c, "L_star": L, "t_star": t, "evaluations": evals, "point_seconds": wall}


def best_known(task, path=os.path.join(os.path.dirname(__file__), "..", "..", "data", "movements", "best_known.json")):
    kind, target = BEST_KNOWN[task]
    with open(path) as f:
        rows = json.load(f)["results"]
    r = [r for r in rows if r["task"] == kind and r["whip"] == "fitted" and r["target"] == target
         and r["movement"] == "single"][0]
    return r["L_star"], r["evaluations"]


def minimum(d):
    ok = [i for i, v in enumerate(d["L_star"]) if not math.isnan(v)]
    if not ok:
        return None
    i = min(ok, key=lambda k: d["L_star"][k])
    return {"index": i, "c": d["c"][i], "L_star": d["L_star"][i], "interior": 0 < i < len(d["c"]) - 1}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root", help="folder holding one sweep output folder per spec (out/studies)")
    ap.add_argument("--out", default="out/impedance.png")
    ap.add_argument("--json", help="write the numbers here")
    a = ap.parse_args()
    data, results = {}, []
    for task, _ in TASKS:
        for rule, _, _ in RULES:
            name = f"impedance_{task}_{rule}"
            table = os.path.join(a.root, name, "table.csv")
            if not os.path.exists(table):
                continue
            d = read(table)
            m = minimum(d)
            data[(task, rule)] = (d, m)
            results.append({"spec": name, **d, "minimum": m})
            print(f"{name}: " + "  ".join(f"c {c:.3g} L* {L:.4f}" for c, L in zip(d["c"], d["L_star"])))
            if m:
                print(f"  minimum L* = {m['L_star']:.5f} m at c = {m['c']:.4g} "
                      f"({'interior' if m['interior'] else 'at an end of the range'}); "
                      f"{d['point_seconds']:.0f} s in points")
    if not data:
        raise SystemExit(f"{a.root}: no impedance_*/table.csv: expected the sweeps' output folders")
    fig, axes = plt.subplots(1, len(TASKS), figsize=(11, 5.6))
    for ax, (task, label) in zip(axes, TASKS):
        for k, (rule, rlabel, style) in enumerate(RULES):
            if (task, rule) not in data:
                continue
            d, m = data[(task, rule)]
            ax.plot(d["c"], d["L_star"], style, color=f"C{k}", ms=4, label=rlabel)
            if m:
                ax.plot([m["c"]], [m["L_star"]], "*", color=f"C{k}", ms=14, mec="k",
                        label=f"minimum: c = {m['c']:.3g}, L* = {m['L_star']:.4f} m")
        L1, n1 = best_known(task)
        ax.plot([1.0], [L1], "kx", ms=9, mew=2, label=f"best known at c = 1: {L1:.4f} m ({n1} evaluations)")
        ax.axvline(1.0, color="k", ls=":", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"arm stiffness scale c (K $\to$ c K)")
        ax.set_ylabel(r"optimised $L^*$ [m]")
        budgets = sorted({n for (t, _), (d, _) in data.items() if t == task for n in d["evaluations"]})
        ax.set_title(f"{label} ({'/'.join(map(str, budgets))} evaluations per c)" if budgets else label)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    save_figure(fig, a.out, json_path=a.json, results=results)


if __name__ == "__main__":
    main()
