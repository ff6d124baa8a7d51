#!/usr/bin/python3
"""Figure 6-5 from `whip decay-fit --plot`: the tip's x(t) of the released
whip, the eq. 6.1 fit c(t) = C e^(-t/tau) sin(2 pi f t + phi) and its envelope
+-C e^(-t/tau).

    whip decay-fit --plot out/decay-fit
    /usr/bin/python3 apps/plots/plot_decay_fit.py out/decay-fit/decay_fit_data.json --out out/decay-fit/decay_fit.png

Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os
import csv
import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data", help="JSON written by whip decay-fit --plot")
    p.add_argument("--out", default="decay_fit.png", help="image file (default decay_fit.png)")
    a = p.parse_args()
    with open(a.data) as f:
        d = json.load(f)
    with open(d["files"]["series"]) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    t = [float(r["t"]) for r in rows]
    x = [1e3 * float(r["tip_x"]) for r in rows]  # mm, as the thesis
    fit = [1e3 * float(r["fit"]) for r in rows]
    tau = d["decay_time_s"]
    env = [1e3 * d["amplitude"] * (math.exp(-s / tau) if tau else 1.0) for s in t]
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot(t, x, lw=1.2, label="simulated tip x")
    ax.plot(t, fit, ":", lw=1.6, color="goldenrod",
            label=f"c(t): C {1e3 * d['amplitude']:.2f} mm, tau {tau:.2f} s, f {d['frequency_hz']:.4f} Hz, "
                  f"phi {d['phase']:.2f}")
    ax.plot(t, env, ":", lw=1.0, color="tab:blue", label="+-C exp(-t/tau)")
    ax.plot(t, [-v for v in env], ":", lw=1.0, color="tab:blue")
    lin = d["linear"]
    ax.set_title(f"linear prediction: f {lin['frequency_hz']:.4f} Hz, tau {lin['decay_time_s']:.2f} s", fontsize=9)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tip x [mm]")
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    fig.suptitle(d["description"], fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(a.out, dpi=120)
    print(a.out)


if __name__ == "__main__":
    main()
