#!/usr/bin/python3
"""Figure 5-2 from `whip spectrum --plot`: per damping b (one column each) the
N-th relative joint angle over the whole record (the analysed segment shaded)
and the power spectrum of the segment: the Hann-windowed, zero-padded
spectrum as a line, the raw unpadded 1/T bins as dots, the linear modes'
frequencies as dotted lines.

    whip spectrum --nodes 3 --length 0.1 --mass 0.02 --stiffness 0.05 --dampings 0,0.0005,0.001 --plot out/spectrum
    /usr/bin/python3 apps/plots/plot_spectrum.py out/spectrum/spectrum_data.json --out out/spectrum/spectrum.png

Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import os
import csv
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def columns(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return [[float(v) for v in col] for col in zip(*rows[1:])]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("data", help="JSON written by whip spectrum --plot")
    p.add_argument("--out", default="spectrum.png", help="image file (default spectrum.png)")
    a = p.parse_args()
    with open(a.data) as f:
        d = json.load(f)
    runs = d["runs"]
    seg = d["segment"]
    # Three rows: the whole signal (the kick sets its scale), the analysed segment on its own scale
    # (hidden behind the kick in the first row), and its spectrum.
    fig, axes = plt.subplots(3, len(runs), figsize=(4.8 * len(runs), 10), squeeze=False)
    for i, r in enumerate(runs):
        t, q = columns(r["files"]["series"])
        top, middle, bottom = axes[0][i], axes[1][i], axes[2][i]
        top.plot(t, q, lw=0.4)
        top.axvspan(seg[0], seg[1], color="orange", alpha=0.15, label=f"segment {seg[0]:g}-{seg[1]:g} s")
        top.set_xlabel("time [s]")
        top.set_ylabel(f"{d['signal'].split()[0]} [rad]")
        top.set_title(f"b = {r['damping']:g} N m s/rad")
        top.legend(fontsize=8, loc="upper right")
        top.grid(alpha=0.3)
        inside = [(x, y) for x, y in zip(t, q) if seg[0] <= x <= seg[1]]
        middle.plot([x for x, _ in inside], [y for _, y in inside], lw=0.5, color="tab:orange")
        middle.set_xlabel("time [s]")
        middle.set_ylabel(f"{d['signal'].split()[0]} [rad]")
        middle.set_title(f"the analysed segment {seg[0]:g}-{seg[1]:g} s, enlarged", fontsize=9)
        middle.grid(alpha=0.3)

        f, amp = columns(r["files"]["spectrum"])
        fr, ampr = columns(r["files"]["raw"])
        bottom.semilogy(f[1:], [x * x for x in amp[1:]], lw=0.8, label=f"Hann, padded to {d['padded_length']}")
        bottom.semilogy(fr[1:], [x * x for x in ampr[1:]], ".", ms=3, color="0.3",
                        label=f"raw bins ({d['raw_bin_width_hz']:g} Hz)")
        for k, fk in enumerate(r["theory_hz"]):
            bottom.axvline(fk, ls=":", color="red", lw=0.9, label="linear modes" if k == 0 else None)
        if r.get("dominant_hz") is not None:
            raw = r.get("raw_bin_hz")
            bottom.set_title(f"peak {r['dominant_hz']:.5f} Hz (raw bin {raw:.4g} Hz)", fontsize=9)
        positive = [x * x for x in amp[1:] if x > 0]
        if positive:
            bottom.set_ylim(max(min(positive), max(positive) * 1e-12), max(positive) * 5)
        bottom.set_xlim(0, f[-1])
        bottom.set_xlabel("frequency [Hz]")
        bottom.set_ylabel("power [rad^2]")
        bottom.legend(fontsize=7, loc="upper right")
        bottom.grid(alpha=0.3)
    fig.suptitle(f"{d['description']}: eq. 4.1 excitation, {d['integrator']} h = {d['dt']:g} s", fontsize=9)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)  # out/... need not exist
    fig.savefig(a.out, dpi=120)
    print(a.out)


if __name__ == "__main__":
    main()
