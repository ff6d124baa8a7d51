#!/usr/bin/python3
"""Figures in the manner of thesis figures 4-3, 4-4 and 4-5 from `whip energy --out DIR`.

    whip energy --method release --node-counts 1,5,10,15,20 --out out/release
    /usr/bin/python3 apps/plots/plot_energy.py out/release --out release.png

One curve per N: the total energy E(t) minus E0, relative to the chain's dynamic
energy |E0 - E_rest| (|E0| itself is dominated by the gravity datum at the pivot);
--absolute plots E(t) in joules instead; excite: --from-time 1.6 (t0 + w); --panels draws one
panel per N, each on its own scale (the symplectic curves oscillate and overlap in one panel).
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import csv
import glob
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return [float(r["t"]) for r in rows], [float(r["total"]) for r in rows], float(rows[0].get("rest", "nan"))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dir", help="directory written by whip energy --out")
    p.add_argument("--out", default="energy.png", help="image file (default energy.png)")
    p.add_argument("--absolute", action="store_true", help="plot E(t) [J] instead of the relative change")
    p.add_argument("--from-time", type=float, default=0.0, help="E0 is E at this time (excite: t0 + w)")
    p.add_argument("--title", default="")
    p.add_argument("--panels", action="store_true", help="one panel per N (own y scale) instead of one overlay")
    a = p.parse_args()
    files = glob.glob(os.path.join(a.dir, "energy_*_N*.csv"))
    if not files:
        raise SystemExit(f"no energy_*_N*.csv in {a.dir}")
    files.sort(key=lambda f: int(re.search(r"_N(\d+)\.csv$", f).group(1)))
    if a.panels:
        fig, axes = plt.subplots(len(files), 1, figsize=(8, 1.6 * len(files) + 0.8), sharex=True, squeeze=False)
        axes = list(axes[:, 0])
    else:
        fig, ax = plt.subplots(figsize=(8, 4.5))
        axes = [ax] * len(files)
    for ax, f in zip(axes, files):
        n = int(re.search(r"_N(\d+)\.csv$", f).group(1))
        t, e, rest = read(f)
        i0 = next(i for i, x in enumerate(t) if x >= a.from_time - 1e-9)
        if a.absolute:
            ax.plot(t, e, lw=0.8, label=f"N = {n}")
        else:
            scale = abs(e[i0] - rest) if rest == rest else abs(e[i0])  # no rest column: |E0|
            ax.plot(t[i0:], [(x - e[i0]) / scale for x in e[i0:]], lw=0.8, label=f"N = {n}")
    ylabel = "total energy [J]" if a.absolute else "(E - E0) / dynamic energy"
    for ax in dict.fromkeys(axes):  # each panel once
        ax.legend(fontsize=8, loc="upper left")
        ax.grid(alpha=0.3)
        ax.set_ylabel(ylabel if not a.panels else "rel. change", fontsize=9 if a.panels else None)
    axes[-1].set_xlabel("time [s]")
    if a.panels:
        fig.suptitle(f"{a.title}\n{ylabel}" if a.title else ylabel, fontsize=10)
    else:
        axes[0].set_title(a.title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(a.out, dpi=150)
    print(a.out)


if __name__ == "__main__":
    main()
