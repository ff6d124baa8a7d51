#!/usr/bin/python3
"""The joint-space zero-torque trajectory of a `two` movement with both
submovements dashed, as in thesis figure 2-2 (eq. 2.2, m = 2).

    whip evaluate --task planar --whip long --movement two --params=P \\
        --out out/long_two.csv --sample-rate 500
    /usr/bin/python3 apps/plots/plot_submovements.py out/long_two.csv --params=P --out two.png

Top row: phi_j(t) per joint (solid, from the CSV's phi_j columns) and each
submovement's contribution phi_ji + Delta_kj s_k(t) (dashed). Bottom row: the
velocities, the sum (solid) and each submovement's bell (dashed). The
parameters are the `two` family's (optimize/movement.hpp): phi_i, phi_m, phi_f,
D1, b2_frac, D2_extra; --t0 the movement start (default 0.1 s).
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def s(u):
    u = min(max(u, 0.0), 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u * u)


def ds(u):
    return 0.0 if u <= 0 or u >= 1 else 30 * (u * (1 - u)) ** 2


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="trajectory CSV of whip evaluate --out")
    p.add_argument("--params", required=True, help="the two movement's parameters, comma-separated")
    p.add_argument("--t0", type=float, default=0.1)
    p.add_argument("--end", type=float, default=None, help="last time shown (default: 0.3 s after the movement)")
    p.add_argument("--title", default="")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    x = [float(v) for v in a.params.split(",")]
    if (len(x) - 3) % 3:
        raise SystemExit(f"--params has {len(x)} values: expected 3 n + 3 (phi_i, phi_m, phi_f, D1, b2_frac, D2_extra)")
    n = (len(x) - 3) // 3
    phi_i, phi_m, phi_f = x[:n], x[n:2 * n], x[2 * n:3 * n]
    d1, b2, d2 = x[3 * n], x[3 * n + 1] * x[3 * n], x[3 * n] * (1 - x[3 * n + 1]) + x[3 * n + 2]
    end = a.end if a.end is not None else a.t0 + max(d1, b2 + d2) + 0.3
    with open(a.csv) as f:  # lines starting with '#' (the provenance) are skipped, as in whip_trajectory.py
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    t = [float(r["t"]) for r in rows if float(r["t"]) <= end]
    fig, ax = plt.subplots(2, n, figsize=(4.2 * n, 6.0), squeeze=False, sharex=True)
    for j in range(n):
        phi = [float(r[f"phi_{j + 1}"]) for r in rows[:len(t)]]
        d_1, d_2 = phi_m[j] - phi_i[j], phi_f[j] - phi_m[j]
        sub1 = [phi_i[j] + d_1 * s((tt - a.t0) / d1) for tt in t]
        sub2 = [phi_i[j] + d_2 * s((tt - a.t0 - b2) / d2) for tt in t]
        ax[0][j].plot(t, phi, "k-", lw=2, label=r"$\phi_0$ (sum)")
        ax[0][j].plot(t, sub1, "C0--", label="submovement 1")
        ax[0][j].plot(t, sub2, "C3--", label="submovement 2")
        ax[0][j].set_ylabel(f"$\\phi_{j + 1}$ [rad]")
        v1 = [d_1 * ds((tt - a.t0) / d1) / d1 for tt in t]
        v2 = [d_2 * ds((tt - a.t0 - b2) / d2) / d2 for tt in t]
        ax[1][j].plot(t, [p_ + q_ for p_, q_ in zip(v1, v2)], "k-", lw=2, label="sum")
        ax[1][j].plot(t, v1, "C0--", label="submovement 1")
        ax[1][j].plot(t, v2, "C3--", label="submovement 2")
        ax[1][j].set_ylabel(f"$\\dot\\phi_{j + 1}$ [rad/s]")
        ax[1][j].set_xlabel("t [s]")
        for r in (0, 1):
            ax[r][j].grid(alpha=0.3)
    ax[0][0].legend(fontsize=8)
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
