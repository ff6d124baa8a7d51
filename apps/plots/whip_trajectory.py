"""Reading a `whip evaluate --out` CSV, shared by the plot scripts.

Columns: t, theta_j, phi_j, tau_j, elbow_{x,y,z}, hand_{x,y,z}, node{k}_{x,y,z},
(with the ball shoulder, theta_w..theta_z and phi_w..phi_z, the quaternions, before theta_4 and phi_4),
tip_{x,y,z}, target_{x,y,z}, q_1..q_n (every joint angle). Lines starting with '#' are skipped. CSVs written before the elbow and hand columns existed are read
too: the arm is then rebuilt from theta_j with table 3.1's segment lengths.
"""
import csv
import json
import math
import os
import re

import numpy as np

# Joint axes (docs/conventions.md): planar arm, spatial arm.
AXES = {2: [(0, -1, 0), (0, -1, 0)], 4: [(0, -1, 0), (-1, 0, 0), (0, 0, 1), (0, -1, 0)]}
UPPER, FORE = 0.294, 0.291  # table 3.1 [m]


def rotation(axis, q):
    u = np.asarray(axis, float)
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return np.eye(3) + np.sin(q) * K + (1 - np.cos(q)) * K @ K


def arm_points(theta, upper=UPPER, fore=FORE):
    """Shoulder, elbow and hand in the world (the upper arm after the last shoulder joint)."""
    axes = AXES[len(theta)]
    R = np.eye(3)
    for a, q in zip(axes[:-1], theta[:-1]):
        R = R @ rotation(a, q)
    elbow = R @ np.array([0, 0, -upper])
    R = R @ rotation(axes[-1], theta[-1])
    hand = elbow + R @ np.array([0, 0, -fore])
    return np.array([np.zeros(3), elbow, hand])


class Trajectory:
    """t (n), theta (n x arm), elbow, hand, tip (n x 3), tip_velocity (n x 3, or None when the CSV has no
    tip_v columns), nodes (n x N x 3), whip_length, movement_end (the first sample with phi = phi_f)."""

    def __init__(self, path, upper=None, fore=None):
        with open(path) as f:
            reader = csv.reader(line for line in f if not line.startswith("#"))  # provenance lines
            header = next(reader)
            data = np.array([[float(v) for v in row] for row in reader])
        if data.size == 0:
            raise SystemExit(f"{path}: no samples")
        col = {h: i for i, h in enumerate(header)}
        xyz = lambda name: data[:, [col[f"{name}_{c}"] for c in "xyz"]]  # noqa: E731
        # The ball shoulder (issue 37): its quaternion's four columns and the elbow's theta_4.
        self.ball = "theta_w" in col
        names = ["w", "x", "y", "z", "4"] if self.ball else None
        self.arm = 4 if self.ball else sum(1 for h in header if h.startswith("theta_"))
        if self.arm not in AXES:
            raise SystemExit(f"{path}: {self.arm} theta_ columns: expected 2 (planar) or 4 (spatial)")
        if self.ball and "hand_x" not in col:
            raise SystemExit(f"{path}: a ball-shoulder CSV without hand_x: expected the elbow and hand columns")
        names = names or [str(j + 1) for j in range(self.arm)]
        n_nodes = sum(1 for h in header if h.startswith("node") and h.endswith("_x"))
        self.t = data[:, col["t"]]
        self.theta = data[:, [col[f"theta_{j}"] for j in names]]
        phi = data[:, [col[f"phi_{j}"] for j in names]] if f"phi_{names[0]}" in col else self.theta
        moving = np.nonzero(np.any(phi != phi[-1], axis=1))[0]
        # t0 + D: the first sample at which the zero-torque trajectory has reached phi_f.
        self.movement_end = float(self.t[min(moving[-1] + 1, len(self.t) - 1)]) if moving.size else float(self.t[0])
        self.nodes = np.stack([xyz(f"node{k + 1}") for k in range(n_nodes)], axis=1)
        self.tip = xyz("tip")
        self.tip_velocity = data[:, [col[f"tip_v{c}"] for c in "xyz"]] if "tip_vx" in col else None
        # The task's target and every joint angle q_i, where the CSV has them (whip evaluate writes both).
        self.target = xyz("target")[0] if "target_x" in col else None
        # q in the model's order: q_i, and a direction node's or the ball shoulder's quaternion (quat<n>_w.., ball<n>_w..).
        q_cols = [i for i, h in enumerate(header) if h.startswith("q_") or re.match(r"(quat|ball)\d+_[wxyz]$", h)]
        self.q = data[:, q_cols] if q_cols else None
        if "hand_x" in col and upper is None and fore is None:
            self.elbow, self.hand = xyz("elbow"), xyz("hand")
        else:
            pts = np.array([arm_points(th, upper or UPPER, fore or FORE) for th in self.theta])
            self.elbow, self.hand = pts[:, 1], pts[:, 2]
        chain0 = np.vstack([self.hand[0], self.nodes[0]])
        self.whip_length = float(np.sum(np.linalg.norm(np.diff(chain0, axis=0), axis=1)))
        self.reach = float(np.linalg.norm(self.elbow[0]) + np.linalg.norm(self.hand[0] - self.elbow[0]))

    def arm_at(self, k):
        """Shoulder, elbow, hand at sample k (3 x 3)."""
        return np.array([np.zeros(3), self.elbow[k], self.hand[k]])

    def chain_at(self, k):
        """Hand, node 1 .. node N at sample k."""
        return np.vstack([self.hand[k], self.nodes[k]])


def target_point(traj, target=None, target_index=None):
    """--target X,Y,Z, or the task's default: R = reach + whip length + 0.01 m at
    (azimuth, elevation) (0, 0), (45, 0), (45, 45) deg for target index 1, 2, 3."""
    if target:
        return np.array([float(v) for v in target.split(",")])
    if getattr(traj, "target", None) is not None and target_index is None:
        return traj.target
    R = traj.reach + traj.whip_length + 0.01
    az, el = {None: (0, 0), 1: (0, 0), 2: (45, 0), 3: (45, 45)}[target_index]
    az, el = math.radians(az), math.radians(el)
    return R * np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])


def closest_approach(traj, target):
    """(sample index, distance) of the sampled tip's closest approach."""
    dist = np.linalg.norm(traj.tip - target, axis=1)
    k = int(np.argmin(dist))
    return k, float(dist[k])


def snapshot_indices(t, start, end, count, always=()):
    times = np.linspace(start, end, max(1, count))
    return sorted(set(int(np.argmin(np.abs(t - x))) for x in times) | set(always))


def run_description(result):
    """'planar task, fitted whip' from a `whip evaluate --json` output or a best.json (its
    provenance command line names --task, --whip or --model, --arm; the defaults are the
    planar task and the fitted whip)."""
    command = result.get("provenance", {}).get("command", "")
    def option(name):
        m = re.search(rf"--{name}[ =](\S+)", command)
        return m.group(1) if m else None
    task = result.get("task") or option("task") or "planar"
    model = option("model")
    whip = f"model {os.path.basename(model)}" if model else f"{option('whip') or 'fitted'} whip"
    arm = option("arm")
    extra = f", {arm} arm" if arm and arm != task else ""
    movement = result.get("movement")
    family = f", {movement} movement" if movement and movement != "single" else ""
    return f"{task} task, {whip}{extra}{family}"


def load_result(path):
    """The JSON object of `whip evaluate --json` (or best.json), or of a folder's best.json."""
    if os.path.isdir(path):
        path = os.path.join(path, "best.json")
    with open(path) as f:
        return json.load(f)


def save_figure(fig, out, dpi=120, json_path=None, results=None):
    """Lays the figure out and writes it to `out` (its folder made, e.g. out/...), and `results`
    as JSON to `json_path` when given; prints what it wrote."""
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=dpi)
    print(f"wrote {out}")
    if json_path:
        with open(json_path, "w") as f:
            json.dump(results, f, indent=2)
