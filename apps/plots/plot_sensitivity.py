#!/usr/bin/python3
"""The sensitivity study's intervals, from `whip sensitivity` (DIR/sensitivity.csv).

    whip sensitivity --target-index 4 --params authors --node-radius 0.02 --out out/sens_t4 --no-plot
    /usr/bin/python3 apps/plots/plot_sensitivity.py out/sens_t4/sensitivity.csv --out sens_t4.png

One horizontal bar per movement parameter: the offsets from the movement over
which it still hits (the authors' criterion), [lower_offset, upper_offset];
a cross marks the first missing offset either way, an arrow a search that hit
up to its cap. The parameter's base value and its interval are written beside
the bar. Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PRETTY = {f"phi_{j}{e}": rf"$\phi_{{{j},{e}}}$" for j in range(1, 5) for e in "if"} | {"D": r"$D$"}


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    if not rows:
        raise SystemExit(f"{path}: no rows: expected the table of whip sensitivity")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv")
    ap.add_argument("--out", required=True, help="the image (PNG, PDF or SVG)")
    ap.add_argument("--title", default="")
    ap.add_argument("--dpi", type=int, default=100)
    a = ap.parse_args()
    rows = read(a.csv)
    fig, ax = plt.subplots(figsize=(9, 0.45 * len(rows) + 1.7))
    for k, r in enumerate(reversed(rows)):
        lo, hi = float(r["lower_offset"]), float(r["upper_offset"])
        ax.barh(k, hi - lo, left=lo, height=0.5, color="tab:blue", alpha=0.7)
        for side, sign in (("lower", -1), ("upper", 1)):
            if r[f"{side}_miss"]:
                ax.plot(float(r[f"{side}_miss"]) - float(r["base"]), k, "x", color="tab:red")
            elif r[f"{side}_stop"] == "cap":
                ax.annotate("", xy=((lo, hi)[sign > 0] + sign * 0.01, k), xytext=((lo, hi)[sign > 0], k),
                            arrowprops=dict(arrowstyle="->", color="tab:gray"))
        ax.text(1.02, k, f"{float(r['base']):+.4f}  [{float(r['lower']):+.4f}, {float(r['upper']):+.4f}]",
                transform=ax.get_yaxis_transform(), va="center", fontsize=8)
    ax.axvline(0.0, color="black", lw=0.8)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels([PRETTY.get(r["parameter"], r["parameter"]) for r in reversed(rows)])
    ax.set_xlabel("offset from the movement [rad or s] (x: first miss)")
    fig.suptitle(a.title or "interval of each parameter over which the movement still hits", fontsize=11)
    fig.tight_layout(rect=(0, 0, 0.74, 0.95))  # room for the values on the right and the title
    fig.savefig(a.out, dpi=a.dpi)


if __name__ == "__main__":
    main()
