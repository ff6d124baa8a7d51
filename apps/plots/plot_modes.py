#!/usr/bin/python3
"""Pole map (thesis figure 5-1) and mode shapes from `whip modes --plot`.

    whip modes --nodes 3 --length 0.1 --mass 0.02 --stiffness 0.05 --dampings 0,0.0005,0.001 --plot out/modes
    /usr/bin/python3 apps/plots/plot_modes.py out/modes/modes_data.json --out out/modes/modes.png

Left: the eigenvalues of the state matrix A (eq. 5.1) in the complex plane, one
marker per damping b, with circles |lambda| = omega of the first run's modes
(figure 5-1's radial grid). Real (overdamped) eigenvalues far left of the
complex ones are counted in the legend, not drawn. Right: the lowest
underdamped modes' shapes (last run: the model's own b by default) as the
chain's small sideways displacement from hanging.
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os
import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def lateral_profile(lengths, shape):
    """Node depths z and the linearised sideways displacements x = sum l_i theta_i
    (theta = R q, the absolute angles) of a mode shape in relative angles q."""
    x, z, theta = [0.0], [0.0], 0.0
    for l, q in zip(lengths, shape):
        theta += q
        x.append(x[-1] + l * theta)
        z.append(z[-1] - l)
    return x, z


def pole_map(ax, runs, zoom=None):
    """The eigenvalues of every run; with zoom = K, only the disc of the K-th lowest mode (the
    lowest modes of a long whip are a blob at the origin of the full map)."""
    markers = "oxs^vD+*"
    if zoom:
        reach = 1.25 * math.hypot(*runs[0]["modes"][zoom - 1]["eigenvalue"])
        runs = [dict(r, modes=[m for m in r["modes"] if math.hypot(*m["eigenvalue"]) <= reach],
                     real_eigenvalues=[x for x in r["real_eigenvalues"] if abs(x) <= reach]) for r in runs]
    complex_re = [m["eigenvalue"][0] for r in runs for m in r["modes"]]
    left = min(complex_re + [0.0])
    width = max(abs(left), 1e-9)
    for i, r in enumerate(runs):
        re = [m["eigenvalue"][0] for m in r["modes"]]
        im = [m["eigenvalue"][1] for m in r["modes"]]
        shown = [x for x in r["real_eigenvalues"] if x >= left - 0.5 * width]
        hidden = len(r["real_eigenvalues"]) - len(shown)
        label = f"b = {r['damping']:g}" + (f" (+{hidden} real below {left - 0.5 * width:.3g})" if hidden else "")
        mk = markers[i % len(markers)]
        line = ax.plot(re + re, im + [-y for y in im], mk, ms=7, mfc="none", label=label)[0]
        ax.plot(shown, [0.0] * len(shown), mk, ms=7, mfc="none", color=line.get_color())
    for k, m in enumerate(runs[0]["modes"], start=1):
        w = math.hypot(*m["eigenvalue"])
        ax.add_patch(plt.Circle((0, 0), w, fill=False, ls=":", lw=0.7, color="0.5"))
        if len(runs[0]["modes"]) <= 10 or (zoom and k <= zoom):
            ax.annotate(str(k), (-w * math.sin(0.35), w * math.cos(0.35)), color="0.4", fontsize=8)
    radius = max([math.hypot(*m["eigenvalue"]) for r in runs for m in r["modes"]] + [1e-9])
    ax.set_xlim(min(-1.1 * radius, 1.1 * (left - 0.5 * width)), 0.2 * radius)  # stable: the left half plane
    ax.axhline(0, color="0.7", lw=0.6)
    ax.axvline(0, color="0.7", lw=0.6)
    ax.set_xlabel("Re(lambda) [1/s]")
    ax.set_ylabel("Im(lambda) [rad/s]")
    ax.set_title(f"the {zoom} lowest modes, enlarged" if zoom else "eigenvalues of A (figure 5-1)")
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(alpha=0.3)


def mode_shapes(ax, lengths, run, count):
    total = sum(lengths)
    ax.plot([0, 0], [0, -total], color="0.7", lw=1, label="rest")
    for k, m in enumerate(run["modes"][:count], start=1):
        x, z = lateral_profile(lengths, m["shape"])
        scale = 0.25 * total / (max(abs(v) for v in x) or 1.0)  # largest sideways displacement L/4
        ax.plot([scale * v for v in x], z, "o-", ms=3, lw=1.2, label=f"mode {k}: {m['frequency_hz']:.4g} Hz")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m] (linearised, scaled)")
    ax.set_ylabel("z [m]")
    ax.set_title(f"lowest mode shapes (b = {run['damping']:g})")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data", help="JSON written by whip modes --plot")
    p.add_argument("--out", default="modes.png", help="image file (default modes.png)")
    p.add_argument("--shapes", type=int, default=4, help="how many of the lowest mode shapes to draw (default 4)")
    a = p.parse_args()
    with open(a.data) as f:
        d = json.load(f)
    many = len(d["runs"][0]["modes"]) > 8
    fig, axes = plt.subplots(1, 3 if many else 2, figsize=(17 if many else 12, 5.5))
    left, right = axes[0], axes[-1]
    pole_map(left, d["runs"])
    if many:
        pole_map(axes[1], d["runs"], zoom=5)
    mode_shapes(right, d["lengths"], d["runs"][-1], a.shapes)
    fig.suptitle(d.get("description", ""), fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(a.out, dpi=120)
    print(a.out)


if __name__ == "__main__":
    main()
