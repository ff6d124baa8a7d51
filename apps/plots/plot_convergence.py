#!/usr/bin/python3
"""Convergence plots: thesis figure 7-10 (and 7-11, 7-15) from `whip optimize --out DIR`,
figures C-1 to C-3 from `whip compare-optimizers --out DIR`.

    whip optimize --task planar --whip short --evals 600 --out out/short
    /usr/bin/python3 apps/plots/plot_convergence.py out/short out/medium out/long --log --out out/convergence.png

    whip compare-optimizers --out out/compare
    /usr/bin/python3 apps/plots/plot_convergence.py out/compare --out out/compare.png [--from-eval 400] [--raw]

Each argument is an evaluations.csv, a convergence.csv, or a directory holding one.
evaluations.csv: one panel per run, L per evaluation (dots) and the best so far (line),
titled with the task, the whip and the algorithm of the run (from the best.json beside it);
--threshold 0.05 shades L < 0.05 m as figure 7-11 does; with --parameters, figure 7-11's
lower half too: each movement parameter of the evaluations with L below the threshold,
against the optimiser's bounds (shaded, from data/movements/bounds.json). convergence.csv: one panel per
whip, one colour per algorithm: the best L so far, the mean over the seeds as a line
and their min..max as a band (--raw: each run's L per evaluation instead;
--seed S: only seed S, as the thesis ran one seed; DIRECT-L and AGS are seed 0).
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import csv
import json
import os
import re
from collections import OrderedDict, defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FormatStrFormatter, LogLocator, NullFormatter  # noqa: E402
from whip_trajectory import run_description  # noqa: E402


def resolve(path):
    if os.path.isdir(path):
        for name in ("evaluations.csv", "convergence.csv"):
            p = os.path.join(path, name)
            if os.path.exists(p):
                return p
        raise SystemExit(f"{path}: no evaluations.csv or convergence.csv in it")
    return path


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def log_axis(ax):
    """A log L axis labelled at 1, 2 and 5 times each power of ten (plain numbers, not 10^k)."""
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
    ax.yaxis.set_minor_formatter(NullFormatter())


def run_title(path):
    """'planar task, fitted whip: direct-l, 600 evaluations' from the best.json beside an evaluations.csv."""
    best = os.path.join(os.path.dirname(os.path.abspath(path)), "best.json")
    if not os.path.exists(best):
        return None
    with open(best) as f:
        result = json.load(f)
    m = re.search(r"--algorithm[ =](\S+)", result.get("provenance", {}).get("command", ""))
    polish = re.search(r"--polish[ =](\S+)", result.get("provenance", {}).get("command", ""))
    algorithm = (m.group(1) if m else "direct-l") + (f" + {polish.group(1)}" if polish else "")
    return f"{run_description(result)}: {algorithm}, {result.get('evaluations', '?')} evaluations"


def plot_evaluations(ax, path, label, args):
    rows = read_rows(path)
    k = np.array([int(r["index"]) for r in rows])
    L = np.array([float(r["L"]) for r in rows])
    best = np.minimum.accumulate(L)
    keep = k >= args.from_eval
    ax.plot(k[keep], L[keep], ".", ms=3, color="tab:blue", alpha=0.6, label="L per evaluation")
    ax.plot(k[keep], best[keep], "-", color="tab:red", lw=1.5, label=f"best so far ({best[-1]:.4f} m)")
    if args.threshold:
        ax.axhspan(0, args.threshold, color="tab:green", alpha=0.12, label=f"L < {args.threshold} m")
        n = int(np.sum(L < args.threshold))
        ax.text(0.99, 0.97, f"{n} evaluations with L < {args.threshold}", transform=ax.transAxes, ha="right", va="top")
    ax.set_title(label)
    ax.set_ylabel("L [m]")
    if args.log:
        log_axis(ax)
    elif args.ymax:
        ax.set_ylim(0, args.ymax)
    ax.legend(loc="upper center", fontsize=8)


def family_bounds(names, path):
    """The optimiser's box for these parameter names: the family in bounds.json whose names they are."""
    with open(path) as f:
        bounds = json.load(f)
    for task in ("planar", "spatial"):
        for family, box in bounds.get(task, {}).items():
            if isinstance(box, dict) and box.get("names") == names:
                return np.array(box["lower"]), np.array(box["upper"])
    raise SystemExit(f"{path}: no movement family has the parameters {', '.join(names)}")


def plot_parameters(fig, grid, path, args):
    """Figure 7-11 (bottom): every parameter of the evaluations with L < threshold, on the bounds' scale."""
    rows = read_rows(path)
    header = list(rows[0].keys())
    names = header[header.index("index") + 1:header.index("L")]
    lower, upper = family_bounds(names, args.bounds)
    L = np.array([float(r["L"]) for r in rows])
    near = L < args.threshold
    if not near.any():
        raise SystemExit(f"{path}: no evaluation has L < {args.threshold} m")
    rng = np.random.default_rng(0)  # the horizontal jitter only
    for j, name in enumerate(names):
        ax = fig.add_subplot(grid[j])
        v = np.array([float(r[name]) for r in rows])[near]
        ax.axhspan(lower[j], upper[j], color="0.85", zorder=0, label="bounds")
        ax.plot(rng.uniform(-0.25, 0.25, v.size), v, ".", ms=3, color="tab:green", alpha=0.7)
        ax.boxplot(v, positions=[0], widths=0.6, showfliers=False)
        pad = 0.05 * (upper[j] - lower[j])
        ax.set_ylim(lower[j] - pad, upper[j] + pad)
        ax.set_xlim(-0.6, 0.6)
        ax.set_xticks([])
        ax.set_title(f"{name}\n{v.mean():.3f} ± {v.std(ddof=1) if v.size > 1 else 0:.3f}", fontsize=8)
        ax.tick_params(labelsize=7)
    fig.text(0.5, 0.03, f"the {int(near.sum())} evaluations with L < {args.threshold} m: each parameter against "
             "the optimiser's bounds (grey)", ha="center", va="bottom", fontsize=8)


def plot_comparison(path, args):
    rows = read_rows(path)
    runs = OrderedDict()  # whip -> algorithm -> seed -> (k, L, best)
    for r in rows:
        if args.seed is not None and r["seed"] != str(args.seed):
            continue
        runs.setdefault(r["whip"], OrderedDict()).setdefault(r["algorithm"], defaultdict(list))[r["seed"]].append(
            (int(r["evaluation"]), float(r["L"]), float(r["best"])))
    whips = list(runs)
    colours = dict(zip(["esch", "direct-l", "ags", "isres"], ["tab:orange", "tab:blue", "tab:green", "tab:red"]))
    if args.raw:
        return plot_raw(runs, colours, args)
    fig, axes = plt.subplots(len(whips), 1, figsize=(8, 3.2 * len(whips)), squeeze=False)
    for ax, whip in zip(axes[:, 0], whips):
        for i, (alg, seeds) in enumerate(runs[whip].items()):
            c = colours.get(alg, f"C{i + 4}")
            n = min(len(v) for v in seeds.values())
            k = np.array([e[0] for e in next(iter(seeds.values()))[:n]])
            keep = k >= args.from_eval
            best = np.array([[e[2] for e in v[:n]] for v in seeds.values()])
            mean = best.mean(axis=0)
            final = best[:, -1]
            text = f"{alg}: {final.mean():.4f}" + (f" ± {final.std(ddof=1):.4f} ({len(final)} seeds)" if len(final) > 1 else "")
            ax.plot(k[keep], mean[keep], "-", color=c, lw=1.6, label=text)
            if len(final) > 1:
                ax.fill_between(k[keep], best.min(axis=0)[keep], best.max(axis=0)[keep], color=c, alpha=0.18)
        ax.set_title(f"{whip} whip")
        ax.set_ylabel("best L so far [m]")
        if args.log:
            log_axis(ax)
        elif args.ymax:
            ax.set_ylim(0, args.ymax)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("evaluation")
    return fig


def plot_raw(runs, colours, args):
    """--raw: one panel per whip (row) and algorithm (column), L per evaluation as dots: the four
    algorithms' lines overplotted in one panel were unreadable."""
    whips = list(runs)
    algorithms = list(dict.fromkeys(a for w in whips for a in runs[w]))
    fig, axes = plt.subplots(len(whips), len(algorithms), figsize=(3.4 * len(algorithms), 2.8 * len(whips)),
                             squeeze=False, sharex=True, sharey=True)
    for r, whip in enumerate(whips):
        for c, alg in enumerate(algorithms):
            ax = axes[r, c]
            for v in runs[whip].get(alg, {}).values():
                k = np.array([e[0] for e in v])
                L = np.array([e[1] for e in v])
                keep = k >= args.from_eval
                ax.plot(k[keep], L[keep], ".", ms=2.5, alpha=0.6, color=colours.get(alg, f"C{c}"))
            ax.set_title(f"{whip} whip, {alg}", fontsize=9)
            ax.grid(alpha=0.3)
            if args.log:
                log_axis(ax)
            elif args.ymax:
                ax.set_ylim(0, args.ymax)
        axes[r, 0].set_ylabel("L [m]")
    for ax in axes[-1]:
        ax.set_xlabel("evaluation")
    return fig


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("inputs", nargs="+", help="evaluations.csv / convergence.csv files or directories")
    p.add_argument("--labels", help="comma-separated panel titles for evaluations.csv inputs")
    p.add_argument("--out", default="convergence.png", help="PNG to write (default convergence.png)")
    p.add_argument("--threshold", type=float, default=0.0, help="shade L below this (figure 7-11 uses 0.05)")
    p.add_argument("--from-eval", type=int, default=1, help="first evaluation plotted (figures C-1..C-3: 400)")
    p.add_argument("--raw", action="store_true", help="comparison: plot each run's L, not the best so far")
    p.add_argument("--seed", type=int, help="comparison: only this seed (the deterministic algorithms' runs are seed 0)")
    p.add_argument("--log", action="store_true", help="logarithmic L axis")
    p.add_argument("--ymax", type=float, help="upper limit of the L axis")
    p.add_argument("--parameters", action="store_true",
                   help="with --threshold and one evaluations.csv: figure 7-11's lower half, the parameters of "
                        "the evaluations below the threshold against the bounds")
    p.add_argument("--bounds", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data",
                                                    "movements", "bounds.json"),
                   help="the movement families' bounds (default: the repository's data/movements/bounds.json)")
    p.add_argument("--dpi", type=int, default=120)
    args = p.parse_args()

    paths = [resolve(x) for x in args.inputs]
    headers = [next(line for line in open(x) if not line.startswith("#")).strip().split(",") for x in paths]
    if any(h[:2] == ["whip", "algorithm"] for h in headers):
        if len(paths) != 1:
            raise SystemExit("give one convergence.csv at a time")
        fig = plot_comparison(paths[0], args)
    elif args.parameters:
        if len(paths) != 1 or not args.threshold:
            raise SystemExit("--parameters needs one evaluations.csv and --threshold")
        label = args.labels or run_title(paths[0]) or os.path.basename(os.path.dirname(os.path.abspath(paths[0])))
        n = len([h for h in headers[0][headers[0].index("index") + 1:headers[0].index("L")]])
        fig = plt.figure(figsize=(max(8, 1.6 * n), 7.2))
        outer = fig.add_gridspec(2, 1, height_ratios=[1.0, 1.1], hspace=0.35)
        ax = fig.add_subplot(outer[0])
        plot_evaluations(ax, paths[0], label, args)
        ax.grid(alpha=0.3)
        ax.set_xlabel("evaluation")
        plot_parameters(fig, outer[1].subgridspec(1, n, wspace=0.6), paths[0], args)
    else:
        labels = args.labels.split(",") if args.labels else [
            run_title(x) or os.path.basename(os.path.dirname(os.path.abspath(x))) for x in paths]
        fig, axes = plt.subplots(len(paths), 1, figsize=(8, 3.0 * len(paths)), squeeze=False, sharex=True)
        for ax, path, label in zip(axes[:, 0], paths, labels):
            plot_evaluations(ax, path, label, args)
            ax.grid(alpha=0.3)
        axes[-1, 0].set_xlabel("evaluation")
    if not args.parameters:
        fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
