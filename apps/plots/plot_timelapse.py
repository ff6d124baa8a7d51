#!/usr/bin/env python3
"""Time-lapse of the arm and the whip: thesis figures 7-9 and 7-14, from a trajectory CSV.

    whip evaluate --task planar --whip short --params=-1.312,1.670,1.565,0.000,0.667 \\
        --trajectory out/short_traj.csv --trajectory-rate 200
    python3 apps/plots/plot_timelapse.py out/short_traj.csv --out timelapse.png

The CSV has the columns t, theta_j, phi_j, tau_j, node{k}_{x,y,z}, tip_{x,y,z}
(`whip evaluate --trajectory`). The arm is drawn from theta_j with the arm of
table 3.1 (upper arm 0.294 m, forearm 0.291 m; --upper/--fore to change),
planar (2 joints) or spatial (4 joints, shown projected on --plane). Snapshots
run from --start (default t0 = 0.1 s) to --end (default: the time of the tip's
closest approach to the target, t*), --count of them, light to dark; the one at
t* is red. The target (default 0.01 m beyond the reach along +x, as the task
puts it) is a cross; the tip's path a dotted line. --strip draws one small
panel per snapshot instead of one overlay.
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Joint axes (docs/conventions.md): planar arm, spatial arm.
AXES = {2: [(0, -1, 0), (0, -1, 0)], 4: [(0, -1, 0), (-1, 0, 0), (0, 0, 1), (0, -1, 0)]}
PLANES = {"xz": (0, 2), "xy": (0, 1), "yz": (1, 2)}


def rotation(axis, q):
    u = np.asarray(axis, float)
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + np.sin(q) * K + (1 - np.cos(q)) * K @ K


def arm_points(theta, upper, fore):
    """Shoulder, elbow and hand in the world (the upper arm after the last shoulder joint)."""
    axes = AXES[len(theta)]
    R = np.eye(3)
    for a, q in zip(axes[:-1], theta[:-1]):
        R = R @ rotation(a, q)
    elbow = R @ np.array([0, 0, -upper])
    R = R @ rotation(axes[-1], theta[-1])
    hand = elbow + R @ np.array([0, 0, -fore])
    return np.array([np.zeros(3), elbow, hand])


def read(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        data = np.array([[float(v) for v in row] for row in reader])
    col = {h: i for i, h in enumerate(header)}
    arm = sum(1 for h in header if h.startswith("theta_"))
    nodes = sum(1 for h in header if h.startswith("node") and h.endswith("_x"))
    if arm not in AXES:
        raise SystemExit(f"{path}: {arm} theta_ columns: expected 2 (planar) or 4 (spatial)")
    t = data[:, col["t"]]
    theta = data[:, [col[f"theta_{j + 1}"] for j in range(arm)]]
    node_xyz = np.stack([data[:, [col[f"node{k + 1}_{c}"] for c in "xyz"]] for k in range(nodes)], axis=1)
    tip = data[:, [col[f"tip_{c}"] for c in "xyz"]]
    return t, theta, node_xyz, tip


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trajectory", help="CSV from whip evaluate --trajectory")
    p.add_argument("--out", default="timelapse.png", help="PNG to write (default timelapse.png)")
    p.add_argument("--start", type=float, default=0.1, help="first snapshot [s] (default t0 = 0.1)")
    p.add_argument("--end", type=float, help="last snapshot [s] (default t*, the closest approach)")
    p.add_argument("--count", type=int, default=10, help="number of snapshots (default 10)")
    p.add_argument("--target", help="target X,Y,Z [m] (default: 0.01 m beyond the reach along +x)")
    p.add_argument("--upper", type=float, default=0.294, help="upper-arm length [m]")
    p.add_argument("--fore", type=float, default=0.291, help="forearm length [m]")
    p.add_argument("--plane", choices=sorted(PLANES), default="xz", help="projection plane (default xz)")
    p.add_argument("--strip", action="store_true", help="one panel per snapshot")
    p.add_argument("--title", default=None)
    p.add_argument("--dpi", type=int, default=120)
    args = p.parse_args()

    t, theta, nodes, tip = read(args.trajectory)
    arm0 = arm_points(theta[0], args.upper, args.fore)
    # The whip length from the first sample: hand to node 1 to ... node N.
    chain0 = np.vstack([arm0[2], nodes[0]])
    whip_length = float(np.sum(np.linalg.norm(np.diff(chain0, axis=0), axis=1)))
    if args.target:
        target = np.array([float(v) for v in args.target.split(",")])
    else:
        target = np.array([args.upper + args.fore + whip_length + 0.01, 0.0, 0.0])
    dist = np.linalg.norm(tip - target, axis=1)
    k_star = int(np.argmin(dist))
    end = args.end if args.end is not None else t[k_star]
    times = np.linspace(args.start, end, max(1, args.count))
    ks = sorted(set(int(np.argmin(np.abs(t - x))) for x in times) | ({k_star} if args.end is None else set()))
    i, j = PLANES[args.plane]
    labels = "xyz"

    def draw(ax, k, colour, lw_arm=2.2, lw_whip=1.2, alpha=1.0):
        arm = arm_points(theta[k], args.upper, args.fore)
        chain = np.vstack([arm[2], nodes[k]])
        ax.plot(arm[:, i], arm[:, j], "-o", color=colour, lw=lw_arm, ms=3, alpha=alpha)
        ax.plot(chain[:, i], chain[:, j], "-", color=colour, lw=lw_whip, alpha=alpha)
        ax.plot(chain[-1, i], chain[-1, j], ".", color=colour, ms=5, alpha=alpha)

    def decorate(ax):
        ax.plot(target[i], target[j], "x", color="k", ms=9, mew=2)
        ax.set_aspect("equal")
        ax.set_xlabel(f"{labels[i]} [m]")
        ax.set_ylabel(f"{labels[j]} [m]")
        ax.grid(alpha=0.3)

    cmap = plt.get_cmap("Blues")
    title = args.title or f"{args.trajectory}: L* = {dist[k_star]:.4f} m at t* = {t[k_star]:.3f} s (sampled)"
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
        for n_, k in enumerate(ks):
            shade = 0.3 + 0.7 * (n_ + 1) / len(ks)
            draw(ax, k, "tab:red" if k == k_star else cmap(shade), alpha=0.9)
        ax.plot(tip[:, i], tip[:, j], ":", color="0.5", lw=0.8, label="tip path")
        ax.plot([], [], "-", color="tab:red", label=f"t* = {t[k_star]:.3f} s")
        decorate(ax)
        ax.legend(loc="lower left", fontsize=8)
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    print(f"wrote {args.out}: {len(ks)} snapshots from {t[ks[0]]:.3f} to {t[ks[-1]]:.3f} s; "
          f"sampled L* {dist[k_star]:.4f} m at {t[k_star]:.3f} s")


if __name__ == "__main__":
    main()
