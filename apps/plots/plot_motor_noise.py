#!/usr/bin/env python3
"""The motor-noise robustness study (issue 19, docs/studies.md), from the tables of
`whip sweep data/sweeps/motor_noise*.json --out out/studies/<spec>`.

    python3 apps/plots/plot_motor_noise.py out/studies --out out/motor_noise.png

Reads <dir>/<spec>/table.csv for each motor_noise spec present (columns index,
noise, noise_duration, draw, L_star, t_star, L_star_continuous, ok, wall_s):
a failed evaluation (ok = 0) counts as a miss. Prints one line per spec (draws,
failed, median, 5 %, 95 % quantile of L*, P(L* < 0.032 m) with its binomial
standard error) and, with --json FILE, writes them there. The figure: left, the
distribution of L* for each task at sigma = 0.01 (cumulative); right, the median
L* (5-95 % band) and P(hit) of the fitted whip against sigma.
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
import numpy as np
from matplotlib.ticker import FormatStrFormatter, LogLocator, NullFormatter  # noqa: E402

HIT = 0.032  # [m]: the expert's 6.4 cm target (chapter 1), as a radius
TASKS = [("motor_noise", "planar, fitted whip"), ("motor_noise_short", "planar, short whip"),
         ("motor_noise_medium", "planar, medium whip"), ("motor_noise_long", "planar, long whip"),
         ("motor_noise_spatial_1", "spatial, target 1"), ("motor_noise_spatial_2", "spatial, target 2"),
         ("motor_noise_spatial_3", "spatial, target 3")]
LEVELS = [("motor_noise_0.0025", 0.0025), ("motor_noise_0.005", 0.005), ("motor_noise", 0.01),
          ("motor_noise_0.02", 0.02)]


def read(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    L = np.array([float(r["L_star"]) if r["ok"] == "1" else math.inf for r in rows])
    wall = sum(float(r["wall_s"]) for r in rows)
    sigma = float(rows[0]["noise"]) if rows else math.nan
    return L, wall, sigma


def stats(name, L, wall, sigma):
    n = len(L)
    ok = np.isfinite(L)
    p = float(np.mean(L < HIT)) if n else math.nan
    return {"spec": name, "sigma": sigma, "draws": n, "failed": int(n - ok.sum()),
            "median": float(np.median(L)), "q05": float(np.quantile(L, 0.05)), "q95": float(np.quantile(L, 0.95)),
            "mean_ok": float(np.mean(L[ok])) if ok.any() else math.nan,
            "p_hit": p, "p_hit_se": math.sqrt(p * (1 - p) / n) if n else math.nan, "point_seconds": wall}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root", help="folder holding one sweep output folder per spec (out/studies)")
    ap.add_argument("--out", default="out/motor_noise.png")
    ap.add_argument("--json", help="write the numbers here")
    a = ap.parse_args()
    data, results = {}, []
    for name in dict.fromkeys([t for t, _ in TASKS] + [lv for lv, _ in LEVELS]):
        table = os.path.join(a.root, name, "table.csv")
        if not os.path.exists(table):
            continue
        data[name] = read(table)
        s = stats(name, *data[name])
        results.append(s)
        print(f"{name:24s} sigma {s['sigma']:<7g} draws {s['draws']:5d} failed {s['failed']:3d}  L* median "
              f"{s['median']:.4f}  5% {s['q05']:.4f}  95% {s['q95']:.4f} m  P(L* < {HIT}) = {s['p_hit']:.3f} "
              f"+- {s['p_hit_se']:.3f}  ({s['point_seconds']:.0f} s in points)")
    if not data:
        raise SystemExit(f"{a.root}: no motor_noise*/table.csv: expected the sweeps' output folders")
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, label in TASKS:
        if name in data:
            L = np.sort(data[name][0])
            left.step(L, np.arange(1, len(L) + 1) / len(L), where="post", label=f"{label} (n = {len(L)})")
    left.axvline(HIT, color="k", ls="--", lw=0.8)
    left.text(HIT * 1.03, 0.05, "6.4 cm target", fontsize=8)
    left.set_xscale("log")
    left.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    left.xaxis.set_major_formatter(FormatStrFormatter("%g"))
    left.xaxis.set_minor_formatter(NullFormatter())
    left.set_xlabel(r"$L^*$ [m]")
    left.set_ylabel(r"fraction of draws with $L^*$ below")
    left.set_title(r"$\sigma$ = 0.01 rad on every angle, 0.01 s on $D$")
    left.legend(fontsize=7, loc="lower right")
    pts = [(sig, stats(n, *data[n])) for n, sig in LEVELS if n in data]
    if pts:
        sig = np.array([p[0] for p in pts])
        med = np.array([p[1]["median"] for p in pts])
        lo = np.array([p[1]["q05"] for p in pts])
        hi = np.array([p[1]["q95"] for p in pts])
        ph = np.array([p[1]["p_hit"] for p in pts])
        right.fill_between(sig, lo, hi, alpha=0.25, label="5-95 %")
        right.plot(sig, med, "o-", label=r"median $L^*$")
        right.axhline(HIT, color="k", ls="--", lw=0.8)
        right.set_xscale("log")
        right.set_yscale("log")
        right.set_xticks(sig)
        right.set_xticklabels([f"{v:g}" for v in sig])
        right.minorticks_off()
        # less than a decade of L*: label 1, 2 and 5 times each power of ten, as plain numbers
        right.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        right.yaxis.set_major_formatter(FormatStrFormatter("%g"))
        right.set_xlabel(r"noise $\sigma$ [rad on angles, s on $D$]")
        right.set_ylabel(r"$L^*$ [m] (fitted whip, planar)")
        twin = right.twinx()
        twin.plot(sig, ph, "s-", color="C3", label="P(hit)")
        twin.axhline(0.9, color="C3", ls=":", lw=0.8)
        twin.set_ylim(0, 1.02)
        twin.set_ylabel(r"P($L^*$ < 0.032 m)", color="C3")
        right.legend(fontsize=7, loc="upper left")
        twin.legend(fontsize=7, loc="lower left")
        right.set_title("fitted whip against the noise level")
    save_figure(fig, a.out, json_path=a.json, results=results)


if __name__ == "__main__":
    main()
