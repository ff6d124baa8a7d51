#!/usr/bin/python3
"""Work-precision diagram from `whip integrators --out FILE.csv`.

    whip integrators --out wp.csv
    /usr/bin/python3 apps/plots/plot_work_precision.py wp.csv --out work_precision.png

Three panels, one curve per integrator (points: step sizes h, or CVODE
tolerances): the tip-position error at T against the wall time, the same
against the right-hand-side evaluations, and the maximum energy error
max|E - E0| / |E0| against the wall time. The dotted line is the tip target
(--target, default 1e-6 m); the ringed point is semi-implicit Euler at
--baseline-dt (default 1e-4). Failed runs are skipped. Tip errors below the
reference's accuracy are drawn at --floor (default 1e-13 m).
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os
import csv
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "semi-implicit-euler": ("C3", "o"),
    "symplectic": ("C0", "s"),
    "rk4": ("C2", "^"),
    "cvode-bdf": ("C1", "D"),
    "cvode-adams": ("C4", "v"),
}


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#")) if r["status"] == "ok"]
    runs = OrderedDict()
    for r in rows:
        runs.setdefault(r["integrator"], []).append(r)
    return runs


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="CSV written by whip integrators --out")
    p.add_argument("--out", default="work_precision.png", help="image file (default work_precision.png)")
    p.add_argument("--target", type=float, default=1e-6, help="tip accuracy line [m] (default 1e-6)")
    p.add_argument("--baseline-dt", type=float, default=1e-4, help="semi-implicit Euler step ringed (default 1e-4)")
    p.add_argument("--floor", type=float, default=1e-13, help="smallest error drawn [m] (default 1e-13)")
    p.add_argument("--title", default="work-precision: release, N = 10, T = 3 s")
    a = p.parse_args()
    runs = read(a.csv)
    if not runs:
        raise SystemExit(f"no successful runs in {a.csv}")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    panels = [
        (axes[0], "wall_s", "tip_error", "wall time [s]", "tip error at T [m]"),
        (axes[1], "evaluations", "tip_error", "right-hand-side evaluations", "tip error at T [m]"),
        (axes[2], "wall_s", "max_energy_error_rel", "wall time [s]", "max |E - E0| / |E0|"),
    ]
    for ax, xk, yk, xl, yl in panels:
        for label, rs in runs.items():
            color, marker = STYLE.get(label, ("k", "x"))
            xs = [float(r[xk]) for r in rs]
            floor = a.floor if yk == "tip_error" else 1e-300
            ys = [max(float(r[yk]), floor) for r in rs]
            ax.loglog(xs, ys, marker=marker, color=color, lw=1, ms=4, label=label)
            for r in rs:
                if label == "semi-implicit-euler" and r["dt"] and abs(float(r["dt"]) - a.baseline_dt) <= 1e-9 * a.baseline_dt:
                    ax.loglog([float(r[xk])], [max(float(r[yk]), floor)], "o", ms=11, mfc="none", mec="k",
                              label=f"Euler h = {a.baseline_dt:g}")
        if yk == "tip_error":
            ax.axhline(a.target, color="k", ls=":", lw=1, label=f"{a.target * 1e6:g} um")
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(alpha=0.3, which="both")
    axes[0].legend(fontsize=8)
    fig.suptitle(a.title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(a.out, dpi=150)
    print(a.out)


if __name__ == "__main__":
    main()
