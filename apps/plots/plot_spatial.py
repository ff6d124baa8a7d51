#!/usr/bin/python3
"""The spatial whip task's motion: thesis figures 8-4 to 8-6, from a trajectory CSV.

    whip evaluate --task spatial --target-index 1 --params thesis \\
        --out out/spatial_t1.csv --sample-rate 200
    /usr/bin/python3 apps/plots/plot_spatial.py out/spatial_t1.csv --target-index 1 --out motion.png
    /usr/bin/python3 apps/plots/plot_spatial.py out/spatial_t1.csv --target-index 1 --arm-paths --out paths.png

Four panels: a 3-D view (camera at --view AZIMUTH,ELEVATION, default the
thesis's 44.353,7.4481 deg) and the xz, xy and yz projections. Default: the arm
and whip at --count snapshots from --start (t0 = 0.1 s) to the tip's closest
approach t* (red), light to dark, the tip's path dotted and the target a cross.
--arm-paths draws figures 8-7 to 8-9 instead: the shoulder (origin), the
elbow's path (orange) and the hand's path (blue) from --start to --end
(default: the later of the movement's end t0 + D and t*), with a few arm
postures in grey (the target is not drawn).
The target is --target X,Y,Z or --target-index 1|2|3 (the task's default
targets, computed from the CSV's arm and whip lengths).
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from matplotlib.ticker import MaxNLocator  # noqa: E402
from whip_trajectory import (Trajectory, closest_approach, load_result, run_description,  # noqa: E402
                             snapshot_indices, target_point)

PLANES = [("xz", 0, 2), ("xy", 0, 1), ("yz", 1, 2)]
THESIS_VIEW = "44.353,7.4481"  # figures 8-4 to 8-6's camera [deg]


def same_limits(ax3, flat, points):
    """One cube around `points` for the 3-D panel. Each projection fills its square panel: when one of
    its coordinates spans under 2/3 of the other (yz: the motion is mostly in x), that one is drawn
    stretched by a round factor, and the panel's title says so."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre, half = (lo + hi) / 2, max(hi - lo) / 2 * 1.05
    for set_lim, c in zip((ax3.set_xlim, ax3.set_ylim, ax3.set_zlim), centre):
        set_lim(c - half, c + half)
    ax3.set_box_aspect((1, 1, 1))
    for ax, i, j in flat:
        span = np.maximum(hi - lo, 1e-9)
        h = max(span[i], span[j]) / 2 * 1.08
        stretch = max(span[i], span[j]) / min(span[i], span[j])
        stretch = float(np.floor(stretch * 2) / 2) if stretch >= 1.5 else 1.0  # a round factor: 2, 2.5, 3, ...
        hi_, hj = (h / stretch, h) if span[i] < span[j] else (h, h / stretch)
        ax.set_xlim(centre[i] - hi_, centre[i] + hi_)
        ax.set_ylim(centre[j] - hj, centre[j] + hj)
        ax.set_aspect(hi_ / hj, adjustable="box")
        if stretch > 1.0:
            name = "xyz"[i] if span[i] < span[j] else "xyz"[j]
            ax.set_title(f"{ax.get_title()} ({name} stretched {stretch:g}x)", fontsize=12)


def panels(view, thesis_view):
    fig = plt.figure(figsize=(11, 10))
    ax3 = fig.add_subplot(2, 2, 1, projection="3d")
    ax3.view_init(elev=view[1], azim=view[0])
    # Four ticks per 3-D axis and the labels pushed clear of them (they collided). The z label is not
    # rotated with the view: at the thesis's camera matplotlib turned it upside down ("[ɯ] z").
    ax3.zaxis.set_rotate_label(False)
    for axis, name in ((ax3.xaxis, "x"), (ax3.yaxis, "y"), (ax3.zaxis, "z")):
        axis.set_major_locator(MaxNLocator(4))
        axis.set_tick_params(labelsize=10, pad=2)
        axis.set_label_text(f"{name} [m]", fontsize=11)
        axis.labelpad = 10
    ax3.zaxis.label.set_rotation(90)
    camera = "the thesis's camera" if thesis_view else f"camera azimuth {view[0]:.0f}, elevation {view[1]:.0f} deg"
    ax3.set_title(f"3-D view ({camera})", fontsize=12)
    flat = []
    for n, (name, i, j) in enumerate(PLANES):
        ax = fig.add_subplot(2, 2, n + 2)
        ax.set_xlabel(f"{name[0]} [m]", fontsize=11)
        ax.set_ylabel(f"{name[1]} [m]", fontsize=11)
        ax.tick_params(labelsize=10)
        ax.set_title(f"{name}-plane view", fontsize=12)
        ax.grid(alpha=0.3)
        flat.append((ax, i, j))
    return fig, ax3, flat


def plot_each(ax3, flat, pts, *args, **kw):
    """The same polyline (n x 3) in the 3-D panel and the three projections."""
    ax3.plot(pts[:, 0], pts[:, 1], pts[:, 2], *args, **kw)
    for ax, i, j in flat:
        ax.plot(pts[:, i], pts[:, j], *args, **kw)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trajectory", help="CSV from whip evaluate --task spatial --out")
    p.add_argument("--out", default="spatial.png", help="PNG to write (default spatial.png)")
    p.add_argument("--target", help="target X,Y,Z [m]")
    p.add_argument("--target-index", type=int, choices=(1, 2, 3), help="spatial target 1, 2 or 3 (default 1)")
    p.add_argument("--start", type=float, default=0.1, help="first snapshot [s] (default t0 = 0.1)")
    p.add_argument("--end", type=float, help="last snapshot [s] (default t*; --arm-paths: max(t0 + D, t*))")
    p.add_argument("--count", type=int, default=12, help="number of snapshots (default 12)")
    p.add_argument("--view", default=THESIS_VIEW, help="3-D camera AZIMUTH,ELEVATION [deg] (default: the thesis's)")
    p.add_argument("--arm-paths", action="store_true", help="figures 8-7 to 8-9: elbow and hand paths")
    p.add_argument("--result", help="JSON of `whip evaluate --json` (or best.json): the title's exact L* and t*")
    p.add_argument("--title", default=None, help="title (default: task, target and L*; never a file path)")
    p.add_argument("--dpi", type=int, default=130)
    args = p.parse_args()

    traj = Trajectory(args.trajectory)
    if traj.arm != 4:
        raise SystemExit(f"{args.trajectory}: {traj.arm} arm joints: expected the spatial task's 4")
    view = [float(v) for v in args.view.split(",")]
    target = target_point(traj, args.target, args.target_index)
    k_star, L_sampled = closest_approach(traj, target)
    t = traj.t
    fig, ax3, flat = panels(view, args.view == THESIS_VIEW)
    extent = [np.zeros((1, 3))]
    if args.arm_paths:
        end = args.end if args.end is not None else max(traj.movement_end, t[k_star])
        sel = (t >= args.start - 1e-12) & (t <= end + 1e-12)
        for k in snapshot_indices(t, args.start, end, 5):
            plot_each(ax3, flat, traj.arm_at(k), "-", color="0.7", lw=1.5)
        plot_each(ax3, flat, traj.elbow[sel], "-", color="tab:orange", lw=1.8, label="elbow path")
        plot_each(ax3, flat, traj.hand[sel], "-", color="tab:blue", lw=1.8, label="hand path")
        plot_each(ax3, flat, np.zeros((1, 3)), "o", color="k", ms=6, label="shoulder")
        extent += [traj.elbow[sel], traj.hand[sel]]
        what = f"arm paths {args.start:.2f} to {end:.2f} s"
    else:
        end = args.end if args.end is not None else t[k_star]
        ks = snapshot_indices(t, args.start, end, args.count, {k_star} if args.end is None else ())
        cmap = plt.get_cmap("Blues")
        for n, k in enumerate(ks):
            colour = "tab:red" if k == k_star else cmap(0.3 + 0.7 * (n + 1) / len(ks))
            plot_each(ax3, flat, traj.arm_at(k), "-o", color=colour, lw=2.0, ms=2.5)
            plot_each(ax3, flat, traj.chain_at(k), "-", color=colour, lw=1.0)
            extent.append(traj.chain_at(k))
        plot_each(ax3, flat, traj.tip[: k_star + 1], ":", color="0.5", lw=0.8, label="tip path")
        plot_each(ax3, flat, np.empty((0, 3)), "-", color="tab:red", label=f"t* = {t[k_star]:.3f} s")
        plot_each(ax3, flat, target[None, :], "x", color="k", ms=9, mew=2, label="target")
        extent.append(target[None, :])
        what = f"{len(ks)} snapshots {t[ks[0]]:.2f} to {t[ks[-1]]:.2f} s"
    same_limits(ax3, flat, np.vstack(extent))
    flat[0][0].legend(loc="lower left", fontsize=10)
    rate = (len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 and t[-1] > t[0] else 0.0
    if args.result:
        r = load_result(args.result)
        best = f"{run_description(r)}: L* = {r['L_star']:.6f} m at t* = {r['t_star']:.4f} s"
    else:
        best = (f"spatial task, target {args.target_index or 1}: L* = {L_sampled:.4f} m at t* = {t[k_star]:.3f} s "
                f"(sampled at {rate:.0f} Hz)")
    fig.suptitle(args.title or f"{best}\n{what}", fontsize=13)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}: {what}; sampled L* {L_sampled:.4f} m at {t[k_star]:.3f} s")


if __name__ == "__main__":
    main()
