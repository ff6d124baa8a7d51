#!/usr/bin/python3
"""The global-search comparison's table and figure (issue 36), from the runs of
scripts/compare-global.sh:

    scripts/compare-global.sh                       # -> out/compare-global/<task>/<method>_s<seed>/
    /usr/bin/python3 scripts/compare-global.py      # -> the table (stdout, or --markdown FILE between its markers)
                                                    #    and docs/figures/global_search.png (--figure)

Per task and method: the best L* at the end of the budget (equal evaluations;
mean ± sd over the seeds and the range for the stochastic methods, DIRECT-L is
deterministic and runs once), at equal wall time on 2 threads (DIRECT-L's best
after half the budget against the batch method's whole budget: the batch
methods evaluate 2 points at a time, DIRECT-L one), and the evaluations to a hit:
the first evaluation with L* < 0.032 m, and within 2 mm of the 0.010 m floor
(L* <= 0.012 m), as the median over the seeds that reached it (k/5 reached).
"""
import argparse
import csv
import glob
import os
import re
import statistics

TASKS = [("short", "planar short"), ("medium", "planar medium"), ("long", "planar long"), ("fitted", "planar fitted"),
         ("t1", "spatial T1"), ("t2", "spatial T2"), ("t3", "spatial T3")]
METHODS = ["direct-l", "cmaes", "pso", "gaco"]
HIT, FLOOR_HIT = 0.032, 0.010 + 0.002
BEGIN, END = "<!-- global-search:begin (written by scripts/compare-global.py) -->", "<!-- global-search:end -->"


def best_so_far(path):
    rows = [r for r in csv.reader(open(path)) if r and not r[0].startswith("#")]
    col = rows[0].index("L")
    out, best = [], float("inf")
    for r in rows[1:]:
        best = min(best, float(r[col]))
        out.append(best)
    return out


def runs(root):
    """{task: {method: [best-so-far list per seed]}}"""
    found = {}
    for path in sorted(glob.glob(os.path.join(root, "*", "*_s*", "run.json"))):
        run = os.path.dirname(path)
        task = os.path.basename(os.path.dirname(run))
        m = re.fullmatch(r"(.+)_s(\d+)", os.path.basename(run))
        found.setdefault(task, {}).setdefault(m.group(1), []).append(best_so_far(os.path.join(run, "evaluations.csv")))
    return found


def first_below(curve, level):
    return next((i + 1 for i, v in enumerate(curve) if v <= level), None)


def spread(values):
    if len(values) == 1:
        return f"{values[0]:.4f}"
    return f"{statistics.mean(values):.4f} ± {statistics.stdev(values):.4f} ({min(values):.4f}–{max(values):.4f})"


def hits(curves, level):
    reached = [n for n in (first_below(c, level) for c in curves) if n is not None]
    if len(curves) == 1:
        return str(reached[0]) if reached else "–"
    return f"{int(statistics.median(reached))} ({len(reached)}/{len(curves)})" if reached else f"– (0/{len(curves)})"


def table(found):
    lines = ["| task | method | evaluations | L* at equal evaluations | L* at equal wall, 2 threads | "
             "evaluations to L* < 0.032 | to L* ≤ 0.012 |", "|---|---|---|---|---|---|---|"]
    for key, name in TASKS:
        for method in METHODS:
            curves = found.get(key, {}).get(method)
            if not curves:
                continue
            n = min(len(c) for c in curves)
            finals = [c[n - 1] for c in curves]
            direct = found.get(key, {}).get("direct-l")
            half = direct[0][n // 2 - 1] if direct and len(direct[0]) >= n else None
            if method == "direct-l":
                wall = f"{half:.4f} (its first {n // 2})"
            elif half is None:
                wall = "–"
            else:
                wall = f"{sum(v < half for v in finals)}/{len(finals)} seeds below DIRECT-L's {half:.4f}"
            lines.append(f"| {name} | {method} | {n} | {spread(finals)} | {wall} | {hits(curves, HIT)} | "
                         f"{hits(curves, FLOOR_HIT)} |")
    return "\n".join(lines)


def figure(found, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, axes = plt.subplots(2, 4, figsize=(16, 7.5))
    for ax, (key, name) in zip(axes.flat, TASKS):
        for method, colour in zip(METHODS, ["k", "tab:blue", "tab:orange", "tab:green"]):
            curves = found.get(key, {}).get(method)
            if not curves:
                continue
            n = min(len(c) for c in curves)
            a = np.array([c[:n] for c in curves])
            x = np.arange(1, n + 1)
            ax.plot(x, a.mean(axis=0), color=colour, label=method if len(curves) == 1 else f"{method} (mean of {len(curves)})")
            if len(curves) > 1:
                ax.fill_between(x, a.min(axis=0), a.max(axis=0), color=colour, alpha=0.15)
        ax.axhline(HIT, color="grey", ls=":", lw=1)
        ax.axhline(FLOOR_HIT, color="grey", ls="--", lw=1)
        ax.set_yscale("log")
        ax.set_title(name)
        ax.set_xlabel("evaluation")
        ax.set_ylabel("best L* so far [m]")
        ax.grid(True, which="both", alpha=0.3)
    axes.flat[-1].axis("off")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle("Global search: best L* so far; bands: min..max over the seeds; dotted 0.032 m, dashed floor + 2 mm")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default="out/compare-global")
    ap.add_argument("--markdown", help="rewrite the table between the markers of this file")
    ap.add_argument("--figure", help="write the figure here (PNG)")
    a = ap.parse_args()
    found = runs(a.root)
    if not found:
        raise SystemExit(f"{a.root}: no finished run (run.json): expected the output of scripts/compare-global.sh")
    text = table(found)
    if a.markdown:
        doc = open(a.markdown).read()
        if BEGIN not in doc or END not in doc:
            raise SystemExit(f"{a.markdown}: the markers {BEGIN} ... {END} are missing")
        head, rest = doc.split(BEGIN, 1)
        open(a.markdown, "w").write(head + BEGIN + "\n\n" + text + "\n\n" + END + rest.split(END, 1)[1])
        print(f"wrote the table into {a.markdown}")
    else:
        print(text)
    if a.figure:
        figure(found, a.figure)


if __name__ == "__main__":
    main()
