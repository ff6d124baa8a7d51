"""The browser viewer of `whip animate TRAJ.csv --out movie.html`: one self-contained HTML file.

The page (apps/plots/viewer.html and viewer.js) gets three.js and its OrbitControls inlined from
Debian's libjs-three ($WHIP_THREE_DIR, default /usr/share/javascript/three) and the trajectory as
one JSON object in <script id="whip-data" type="application/json">:

    t          sample times [s]
    points     per sample, the flattened x, y, z of shoulder, elbow, hand, node 1 .. node N (tip last)
    tip_speed  per sample [m/s] (the CSV's tip_vx..vz, else finite differences)
    target     x, y, z [m]
    t_star     the time of the sample of the tip's closest approach (the frame marked t*), and L_star
    spatial    true for 4 arm joints (the view starts oblique; planar runs start facing the x-z plane)

Positions are rounded to 1e-7 m and times to 1e-9 s. The page exposes window.whipViewer =
{time, tip: [x, y, z], tStar, playing, slowFactor, seek(t), play(), pause(), webgl}; seek(t) shows
the last sample at or before t (so seek(t_star) shows t* exactly).
"""
import json
import os

import numpy as np
from whip_trajectory import closest_approach

THREE_DIR = os.environ.get("WHIP_THREE_DIR", "/usr/share/javascript/three")
THREE_FILES = ("three.min.js", "examples/js/controls/OrbitControls.js")
HERE = os.path.dirname(os.path.abspath(__file__))


def three_sources():
    """The inlined scripts, or SystemExit naming the missing file and the package."""
    sources = []
    for name in THREE_FILES:
        path = os.path.join(THREE_DIR, name)
        if not os.path.isfile(path):
            raise SystemExit(f"{path}: not found: the HTML viewer needs three.js (Debian libjs-three)")
        with open(path, encoding="utf-8") as f:
            sources.append(f.read().replace("</script", "<\\/script"))
    return sources


def tip_speed(traj):
    if getattr(traj, "tip_velocity", None) is not None:
        return np.linalg.norm(traj.tip_velocity, axis=1)
    if len(traj.t) < 2:
        return np.zeros(len(traj.t))
    return np.linalg.norm(np.gradient(traj.tip, traj.t, axis=0), axis=1)


def viewer_data(traj, target, title):
    k_star, l_star = closest_approach(traj, target)
    n = len(traj.t)
    points = np.concatenate([np.zeros((n, 1, 3)), traj.elbow[:, None], traj.hand[:, None], traj.nodes], axis=1)
    return {
        "title": title,
        "t": [round(float(v), 9) for v in traj.t],
        "points": np.round(points.reshape(n, -1), 7).tolist(),
        "tip_speed": np.round(tip_speed(traj), 4).tolist(),
        "target": [float(v) for v in target],
        "t_star": float(traj.t[k_star]),
        "L_star": l_star,
        "spatial": traj.arm == 4,
    }


def write_viewer(traj, target, out, title):
    """Writes the page to `out`; returns the number of samples embedded."""
    three, orbit = three_sources()
    with open(os.path.join(HERE, "viewer.html"), encoding="utf-8") as f:
        page = f.read()
    with open(os.path.join(HERE, "viewer.js"), encoding="utf-8") as f:
        script = f.read()
    data = json.dumps(viewer_data(traj, target, title), separators=(",", ":")).replace("</", "<\\/")
    for key, text in (("THREE", three), ("ORBIT", orbit), ("VIEWER", script), ("DATA", data)):
        page = page.replace(f"@WHIP_{key}@", text, 1)
    with open(out, "w", encoding="utf-8") as f:
        f.write(page)
    return len(traj.t)
