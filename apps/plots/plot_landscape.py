#!/usr/bin/python3
"""The L* landscape: thesis figures 7-12 and 7-13, from `whip landscape --out FILE.csv`.

    whip landscape --whip short --ranges thesis --out out/landscape_short.csv
    /usr/bin/python3 apps/plots/plot_landscape.py out/landscape_short.csv --out landscape.png

    whip landscape --whip short --ranges thesis --damping-sweep --out out/landscape_sweep.csv
    /usr/bin/python3 apps/plots/plot_landscape.py out/landscape_sweep.csv --out landscape_sweep.png

The CSV has the columns damping,<param_a>,<param_b>,L,t_star,ok. One column of
panels per damping value: a 3-D surface of L* over the two parameters above a
top-down map with the grid's minimum marked (--style surface|map|both, default
both; with one style the panels go two to a row). --view AZ,EL sets the
surface camera in matplotlib's convention; --thesis-view uses the camera of
figure 7-13 (right), given there as MATLAB's (44.3242, 29.3597), i.e.
matplotlib azimuth 44.3242 - 90. Failed evaluations (ok = 0) are left blank.
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os
import csv
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402
import numpy as np  # noqa: E402

# Axis labels: phi_<j><i|f> (planar j = 1, 2; spatial j = 1..4) and D.
PRETTY = {f"phi_{j}{e}": rf"$\phi_{{{j},{e}}}$ [rad]" for j in range(1, 5) for e in "if"} | {"D": r"$D$ [s]"}


def read(path):
    with open(path) as f:
        reader = csv.reader(line for line in f if not line.startswith("#"))
        header = next(reader)
        rows = [r for r in reader if r]
    name_a, name_b = header[1], header[2]
    grids = OrderedDict()
    for r in rows:
        grids.setdefault(r[0], []).append((float(r[1]), float(r[2]), float(r[3]), r[5] != "0" if len(r) > 5 else True))
    out = OrderedDict()
    for b, pts in grids.items():
        a_vals = sorted(set(p[0] for p in pts))
        b_vals = sorted(set(p[1] for p in pts))
        ia = {v: k for k, v in enumerate(a_vals)}
        ib = {v: k for k, v in enumerate(b_vals)}
        Z = np.full((len(a_vals), len(b_vals)), np.nan)
        for a, bb, L, ok in pts:
            Z[ia[a], ib[bb]] = L if ok else np.nan
        out[b] = (np.array(a_vals), np.array(b_vals), Z)
    return name_a, name_b, out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="CSV from whip landscape --out")
    p.add_argument("--out", default="landscape.png", help="PNG to write (default landscape.png)")
    p.add_argument("--style", choices=["surface", "map", "both"], default="both")
    p.add_argument("--view", default="-60,30", help="surface camera azimuth,elevation [deg], matplotlib's convention")
    p.add_argument("--thesis-view", action="store_true",
                   help="figure 7-13 (right)'s camera: MATLAB view(44.3242, 29.3597)")
    p.add_argument("--zmax", type=float, help="upper limit of the L* axis / colour scale")
    p.add_argument("--dpi", type=int, default=100)
    args = p.parse_args()

    name_a, name_b, grids = read(args.csv)
    az, el = (float(v) for v in args.view.split(","))
    if args.thesis_view:
        az, el = 44.3242 - 90.0, 29.3597  # MATLAB's azimuth is measured from -y, matplotlib's from +x
    # One column per damping value: the surface above its map (--style both), or one panel each, two to a row.
    n = len(grids)
    if args.style == "both":
        rows, cols = (1, 2) if n == 1 else (2, n)
    else:
        cols = min(2, n)
        rows = (n + cols - 1) // cols
    fig = plt.figure(figsize=(5.2 * cols, 4.6 * rows))
    zmax = args.zmax or max(np.nanmax(Z) for _, _, Z in grids.values())
    zmin = min(np.nanmin(Z) for _, _, Z in grids.values())
    for r, (b, (A, B, Z)) in enumerate(grids.items()):
        BB, AA = np.meshgrid(B, A)
        k = np.nanargmin(Z)
        ka, kb = np.unravel_index(k, Z.shape)
        label = f"b = {b} N m s/rad\nmin L* {Z[ka, kb]:.4f} m at ({A[ka]:.3f}, {B[kb]:.3f})"
        surface_at, map_at = (r + 1, r + 1 + n) if args.style == "both" else (r + 1, r + 1)
        if args.style in ("surface", "both"):
            ax = fig.add_subplot(rows, cols, surface_at, projection="3d")
            ax.plot_surface(AA, BB, np.minimum(Z, zmax), cmap="viridis", vmin=zmin, vmax=zmax, linewidth=0,
                            antialiased=True, rstride=1, cstride=1)
            ax.set_xlabel(PRETTY.get(name_a, name_a), fontsize=10)
            ax.set_ylabel(PRETTY.get(name_b, name_b), fontsize=10)
            ax.set_zlabel(r"$L^*$ [m]", fontsize=10)
            for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # four ticks per axis: the labels collided
                axis.set_major_locator(MaxNLocator(4))
                axis.set_tick_params(labelsize=9, pad=1)
            ax.set_zlim(zmin, zmax)
            ax.view_init(elev=el, azim=az)
            ax.set_title(label, fontsize=11)
        if args.style in ("map", "both"):
            ax = fig.add_subplot(rows, cols, map_at)
            # The same axes as the surface: the first parameter across, the second up.
            im = ax.pcolormesh(A, B, Z.T, shading="nearest", cmap="viridis", vmin=zmin, vmax=zmax)
            ax.plot(A[ka], B[kb], "r*", ms=12, label=f"grid minimum {Z[ka, kb]:.4f} m")
            ax.set_xlabel(PRETTY.get(name_a, name_a), fontsize=10)
            ax.set_ylabel(PRETTY.get(name_b, name_b), fontsize=10)
            ax.tick_params(labelsize=9)
            ax.legend(fontsize=9, loc="upper right")
            fig.colorbar(im, ax=ax, label=r"$L^*$ [m]")
            if args.style == "map":
                ax.set_title(label, fontsize=11)
    first = next(iter(grids.values()))[2]
    fig.suptitle(f"L* over {name_a}, {name_b}: {first.shape[0]} x {first.shape[1]} = {first.size} points per "
                 f"damping b" + ("" if args.style == "map" else f"; surface camera azimuth {az:.0f}, elevation "
                                 f"{el:.0f} deg"), fontsize=12)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}: {len(grids)} damping value(s), {name_a} x {name_b}")


if __name__ == "__main__":
    main()
