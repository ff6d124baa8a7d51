#!/usr/bin/python3
"""Animation of the arm and the whip from a trajectory CSV (`whip animate`).

    whip evaluate --task planar --whip fitted --params=-1.367,0.015,1.571,0.054,0.810 \\
        --out out/anim/trajectory.csv --sample-rate 200
    /usr/bin/python3 apps/plots/animate.py out/anim/trajectory.csv --out out/anim/movie.gif

Draws the arm (shoulder, elbow, hand), the whip's nodes, the target (a red cross)
and the tip's recent path, fading, with a legend. Frame f shows the sample at or
before its simulated time; the frame nearest t* (the tip's closest approach in the
CSV) shows exactly the t* sample and says so. The movie runs at real time slowed
by --slow X, and, unless --steady, slower still while the tip moves more than
MAX_TIP_STEP of the view per frame (each such frame says "slow motion Nx").
With --steady the movie lasts X T for a trajectory of T seconds and has
round(X T fps) frames. Planar runs (2 arm joints) are drawn in the x-z plane,
spatial runs (4) in a 3-D view. GIF through Pillow (python3-pil), MP4 through
ffmpeg, HTML: the browser viewer of whip_viewer.py (three.js from libjs-three).
--frame FILE.png also writes the frame at --frame-time (default t*). Needs
python3-matplotlib.
"""
import argparse
import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from whip_trajectory import Trajectory, closest_approach, target_point  # noqa: E402
from whip_viewer import tip_speed  # noqa: E402

TRACE_S = 0.25  # the tip trace covers this much simulated time
MAX_TIP_STEP = 0.02  # without --steady, the tip moves at most this share of the view's width per frame


def sample_at(t, time):
    """The last sample at or before `time` (clamped to the record)."""
    return int(np.clip(np.searchsorted(t, time + 1e-12, side="right") - 1, 0, len(t) - 1))


def frame_schedule(t, speed, slow, fps, max_step=None, k_star=None):
    """(sample index, slow-down factor beyond --slow) of each frame. Steady (max_step None): frame f
    shows simulated time t0 + f / (fps slow). Otherwise a frame advances by at most max_step / |v_tip|
    (metres over m/s). The frame nearest t[k_star] shows sample k_star itself."""
    samples, factors, time, step = [], [], float(t[0]), 1.0 / (fps * slow)
    end = float(t[-1]) if max_step is not None else float(t[0]) + max(1, int(round((t[-1] - t[0]) * slow * fps))) * step
    while time < end - 1e-12 or not samples:
        k = sample_at(t, time)
        dt = step if max_step is None else min(step, max_step / max(float(speed[k]), 1e-12))
        samples.append(k)
        factors.append(step / dt)
        time = t[0] + len(samples) * step if max_step is None else time + dt
    if k_star is not None:
        frame_times = np.asarray(t)[samples]
        samples[int(np.argmin(np.abs(frame_times - t[k_star])))] = k_star
    return np.array(samples), np.array(factors)


def legend(ax, spatial):
    handles = [Line2D([], [], color="0.35", lw=4, marker="o", ms=5, label="arm"),
               Line2D([], [], color="saddlebrown", lw=1.5, label="whip"),
               Line2D([], [], color="red", marker="x", lw=0, ms=8, mew=2, label="target"),
               Line2D([], [], color="blue", marker="o", lw=0, ms=3, label=f"tip trace (last {TRACE_S:g} s)")]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8, framealpha=0.8,
              borderaxespad=0.0)


class Scene:
    def __init__(self, traj, target, spatial):
        self.traj, self.target, self.spatial = traj, target, spatial
        self.fig = plt.figure(figsize=(7.2, 4.8), dpi=80)
        self.fig.subplots_adjust(left=0.1, right=0.72)
        pts = np.concatenate([traj.elbow, traj.hand, traj.nodes.reshape(-1, 3), traj.tip, target[None, :],
                              np.zeros((1, 3))])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        centre, half = (lo + hi) / 2, max(float(np.max(hi - lo)) / 2, 0.1) * 1.05
        self.width = 2 * half
        if spatial:
            self.ax = self.fig.add_subplot(projection="3d")
            for set_lim, c in zip((self.ax.set_xlim, self.ax.set_ylim, self.ax.set_zlim), centre):
                set_lim(c - half, c + half)
            self.ax.set_box_aspect((1, 1, 1))
            self.ax.set_zlabel("z [m]")
            self.ax.set_ylabel("y [m]")
            self.ax.scatter(*target, marker="x", color="red", s=60)
            self.arm, = self.ax.plot([], [], [], "-o", color="0.35", lw=4, ms=5)
            self.whip, = self.ax.plot([], [], [], "-", color="saddlebrown", lw=1.5)
            self.trace = self.ax.scatter([], [], [], s=4)
        else:
            self.ax = self.fig.add_subplot()
            self.ax.set_xlim(centre[0] - half, centre[0] + half)
            self.ax.set_ylim(centre[2] - half, centre[2] + half)
            self.ax.set_aspect("equal")
            self.ax.set_ylabel("z [m]")
            self.ax.plot(target[0], target[2], "x", color="red", ms=10, mew=2)
            self.arm, = self.ax.plot([], [], "-o", color="0.35", lw=4, ms=5)
            self.whip, = self.ax.plot([], [], "-", color="saddlebrown", lw=1.5)
            self.trace = self.ax.scatter([], [], s=4)
        self.ax.set_xlabel("x [m]")
        legend(self.ax, spatial)
        self.title = self.ax.set_title("")
        self.k_star = closest_approach(traj, target)[0]
        self.trace_samples = max(1, int(round(TRACE_S / max(float(np.median(np.diff(traj.t))), 1e-9)))) \
            if len(traj.t) > 1 else 1

    def draw(self, k, factor=1.0):
        tr = self.traj
        arm, chain = tr.arm_at(k), tr.chain_at(k)
        recent = tr.tip[max(0, k - self.trace_samples):k + 1]
        alpha = np.linspace(0.05, 1.0, len(recent))
        colours = np.zeros((len(recent), 4))
        colours[:, 2] = 1.0
        colours[:, 3] = alpha
        if self.spatial:
            self.arm.set_data(arm[:, 0], arm[:, 1])
            self.arm.set_3d_properties(arm[:, 2])
            self.whip.set_data(chain[:, 0], chain[:, 1])
            self.whip.set_3d_properties(chain[:, 2])
            self.trace._offsets3d = (recent[:, 0], recent[:, 1], recent[:, 2])
        else:
            self.arm.set_data(arm[:, 0], arm[:, 2])
            self.whip.set_data(chain[:, 0], chain[:, 2])
            self.trace.set_offsets(recent[:, [0, 2]])
        self.trace.set_color(colours)
        d = float(np.linalg.norm(tr.tip[k] - self.target))
        star = "   t* (closest approach)" if k == self.k_star else ""
        slowed = f"\nslow motion {factor:.0f}x" if factor > 1.5 else ""
        self.title.set_text(f"t = {tr.t[k]:.3f} s   tip to target {d:.3f} m{star}{slowed}")
        return self.arm, self.whip, self.trace, self.title


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trajectory", help="CSV from whip evaluate --out")
    p.add_argument("--out", required=True, help="FILE.gif (Pillow), FILE.mp4 (ffmpeg) or FILE.html (browser viewer)")
    p.add_argument("--slow", type=float, default=1.0, help="slow-motion factor X (default 1: real time)")
    p.add_argument("--fps", type=int, default=25, help="frames per second of the movie (default 25)")
    p.add_argument("--steady", action="store_true", help="no extra slow-down while the tip is fast")
    p.add_argument("--target", help="target X,Y,Z [m] (default: the CSV's target columns)")
    p.add_argument("--frame", help="also write one frame here (PNG)")
    p.add_argument("--frame-time", type=float, help="time of that frame [s] (default t*, the closest approach)")
    p.add_argument("--title", help="the HTML viewer's title (default: the CSV's name)")
    a = p.parse_args()
    if not (a.slow > 0) or a.fps < 1:
        sys.exit(f"--slow {a.slow} --fps {a.fps}: expected X > 0 and an integer fps >= 1")
    traj = Trajectory(a.trajectory)
    target = target_point(traj, a.target)
    if a.out.lower().endswith(".html"):
        from whip_viewer import write_viewer
        n = write_viewer(traj, target, a.out, a.title or os.path.basename(a.trajectory))
        print(f"{a.out}: the browser viewer, {n} samples")
    scene = Scene(traj, target, traj.arm == 4)
    if a.frame:
        k = scene.k_star if a.frame_time is None else int(np.argmin(np.abs(traj.t - a.frame_time)))
        scene.draw(k)
        scene.fig.savefig(a.frame)
    if a.out.lower().endswith(".html"):
        return
    max_step = None if a.steady else MAX_TIP_STEP * scene.width
    samples, factors = frame_schedule(traj.t, tip_speed(traj), a.slow, a.fps, max_step, scene.k_star)
    movie = animation.FuncAnimation(scene.fig, lambda f: scene.draw(int(samples[f]), a.slow * factors[f]),
                                    frames=len(samples), blit=False)
    if a.out.lower().endswith(".gif"):
        writer = animation.PillowWriter(fps=a.fps)
    elif a.out.lower().endswith(".mp4"):
        if shutil.which("ffmpeg") is None:
            sys.exit("MP4 needs ffmpeg on PATH (Debian ffmpeg); write a .gif instead")
        writer = animation.FFMpegWriter(fps=a.fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
    else:
        sys.exit(f"--out {a.out}: expected FILE.gif, FILE.mp4 or FILE.html")
    movie.save(a.out, writer=writer)
    print(f"{a.out}: {len(samples)} frames at {a.fps} fps ({len(samples) / a.fps:.2f} s, slowed {a.slow:g}x, "
          f"up to {a.slow * factors.max():.0f}x while the tip is fast)")


if __name__ == "__main__":
    main()
