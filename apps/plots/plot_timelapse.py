#!/usr/bin/python3
"""Time-lapse of the arm and the whip: thesis figures 7-9 and 7-14, from a trajectory CSV.

    whip evaluate --task planar --whip short --params=-1.312,1.670,1.565,0.000,0.667 \\
        --out out/short_traj.csv --sample-rate 200
    /usr/bin/python3 apps/plots/plot_timelapse.py out/short_traj.csv --out out/timelapse.png

With --result (the JSON `whip evaluate --json` printed, or a best.json) the title names the
task and the whip and gives the exact L* and t* of that result; without it, the L* sampled
from the CSV (at its --sample-rate) is shown and said to be sampled.

The CSV has the columns t, theta_j, phi_j, tau_j, elbow_{x,y,z}, hand_{x,y,z},
node{k}_{x,y,z}, tip_{x,y,z} (`whip evaluate --out`; apps/plots/whip_trajectory.py
reads it). The arm is drawn from the elbow and hand columns (or, with
--upper/--fore, rebuilt from theta_j), planar (2 joints) or spatial (4 joints,
shown projected on --plane; apps/plots/plot_spatial.py draws the 3-D views). Snapshots
run from --start (default t0 = 0.1 s) to --end (default: the time of the tip's
closest approach to the target, t*), --count of them, light to dark by time (the
colour bar); the one at t* is red. The target (default: the result's, else 0.01 m
beyond the reach along +x, as the task puts it) is a cross; the tip's path a dotted line. --strip draws one small
panel per snapshot instead of one overlay.
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap, Normalize  # noqa: E402
from whip_trajectory import (Trajectory, closest_approach, load_result, run_description,  # noqa: E402
                             snapshot_indices, target_point)

PLANES = {"xz": (0, 2), "xy": (0, 1), "yz": (1, 2)}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trajectory", help="CSV from whip evaluate --out")
    p.add_argument("--out", default="timelapse.png", help="PNG to write (default timelapse.png)")
    p.add_argument("--start", type=float, default=0.1, help="first snapshot [s] (default t0 = 0.1)")
    p.add_argument("--end", type=float, help="last snapshot [s] (default t*, the closest approach)")
    p.add_argument("--count", type=int, default=10, help="number of snapshots (default 10)")
    p.add_argument("--target", help="target X,Y,Z [m] (default: 0.01 m beyond the reach along +x)")
    p.add_argument("--target-index", type=int, choices=(1, 2, 3), help="spatial target 1, 2 or 3 (table 8.2)")
    p.add_argument("--upper", type=float, help="upper-arm length [m] (default: the CSV's elbow and hand columns)")
    p.add_argument("--fore", type=float, help="forearm length [m] (default: the CSV's elbow and hand columns)")
    p.add_argument("--plane", choices=sorted(PLANES), default="xz", help="projection plane (default xz)")
    p.add_argument("--strip", action="store_true", help="one panel per snapshot")
    p.add_argument("--result", help="JSON of `whip evaluate --json` (or best.json): the title's task, whip, L* and t*")
    p.add_argument("--title", default=None, help="title (default: from --result, else the sampled L*)")
    p.add_argument("--dpi", type=int, default=120)
    args = p.parse_args()

    traj = Trajectory(args.trajectory, args.upper, args.fore)
    t, tip = traj.t, traj.tip
    result = load_result(args.result) if args.result else None
    if result and not args.target and not args.target_index and "target" in result:
        args.target = ",".join(repr(x) for x in result["target"])
    target = target_point(traj, args.target, args.target_index)
    k_star, L_sampled = closest_approach(traj, target)
    end = args.end if args.end is not None else t[k_star]
    ks = snapshot_indices(t, args.start, end, args.count, {k_star} if args.end is None else ())
    i, j = PLANES[args.plane]
    labels = "xyz"

    def draw(ax, k, colour, lw_arm=2.2, lw_whip=1.2, alpha=1.0):
        arm, chain = traj.arm_at(k), traj.chain_at(k)
        ax.plot(arm[:, i], arm[:, j], "-o", color=colour, lw=lw_arm, ms=3, alpha=alpha)
        ax.plot(chain[:, i], chain[:, j], "-", color=colour, lw=lw_whip, alpha=alpha)
        ax.plot(chain[-1, i], chain[-1, j], ".", color=colour, ms=5, alpha=alpha)

    def decorate(ax):
        ax.plot(target[i], target[j], "x", color="k", ms=9, mew=2, label="target")
        ax.set_aspect("equal")
        ax.set_xlabel(f"{labels[i]} [m]")
        ax.set_ylabel(f"{labels[j]} [m]")
        ax.grid(alpha=0.3)

    # Light to dark by time: the colour bar's scale (the upper 70 % of Blues, so the first snapshot shows).
    cmap = LinearSegmentedColormap.from_list("snapshots", plt.get_cmap("Blues")(np.linspace(0.3, 1.0, 256)))
    norm = Normalize(t[ks[0]], t[ks[-1]] if t[ks[-1]] > t[ks[0]] else t[ks[0]] + 1e-9)
    rate = (len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 and t[-1] > t[0] else 0.0
    if args.title:
        title = args.title
    elif result:
        title = (f"{run_description(result)}: L* = {result['L_star']:.6f} m at t* = {result['t_star']:.4f} s")
    else:
        title = f"time-lapse: L* = {L_sampled:.4f} m at t* = {t[k_star]:.3f} s (sampled at {rate:.0f} Hz)"
    if args.strip:
        n = len(ks)
        cols = min(n, 5)
        rows = (n + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(3.0 * cols, 2.6 * rows), squeeze=False, sharex=True, sharey=True)
        for ax in axes.flat[n:]:
            ax.axis("off")
        for ax, k in zip(axes.flat, ks):
            draw(ax, k, "tab:red" if k == k_star else "tab:blue")
            ax.plot(tip[: k + 1, i], tip[: k + 1, j], ":", color="0.5", lw=0.8)
            decorate(ax)
            ax.set_title(f"t = {t[k]:.3f} s", fontsize=9)
        fig.suptitle(title, fontsize=10)
    else:
        fig, ax = plt.subplots(figsize=(8, 6))
        for k in ks:
            draw(ax, k, "tab:red" if k == k_star else cmap(norm(t[k])), alpha=0.9)
        ax.plot(tip[:, i], tip[:, j], ":", color="0.5", lw=0.8, label="tip path")
        ax.plot([], [], "-", color="tab:red", label=f"closest approach, t* = {t[k_star]:.3f} s")
        decorate(ax)
        ax.legend(loc="lower left", fontsize=8)
        bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.8, pad=0.02)
        bar.set_label("snapshot time t [s]")
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}: {len(ks)} snapshots from {t[ks[0]]:.3f} to {t[ks[-1]]:.3f} s; "
          f"sampled L* {L_sampled:.4f} m at {t[k_star]:.3f} s")


if __name__ == "__main__":
    main()
