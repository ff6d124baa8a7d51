#!/usr/bin/python3
"""Tapered whips and tip speed (issue 19, docs/studies.md), from the merged tables of
`whip sweep data/sweeps/taper_*.json --out out/studies/<spec>` and the h/2 check's rows
(`scripts/check-tip-speed.py ... --json FILE`).

    /usr/bin/python3 apps/plots/plot_taper.py out/studies --check out/taper_check.json --out out/taper.png

Reads <dir>/taper_tip_speed_{uniform,mass_scaled}/table.json (the peak tip speed of each
tip-speed optimisation) and <dir>/taper_l_star_{uniform,mass_scaled}/table.json (L* of each
L*-optimisation). Prints the table (taper, stiffness rule, peak speed at h, at h/2 from --check,
their relative difference, L* of the L*-optimised movement) as Markdown. The figure: left, the
peak tip speed against the taper ratio m_N/m_1 (log x) for both stiffness rules, the speed of
sound dashed; right, L* of the L*-optimised movements against the taper ratio.
Needs python3-matplotlib (Debian; where pyenv shadows it, run /usr/bin/python3).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RULES = [("uniform", "uniform k, b (the fitted whip's)"), ("mass_scaled", "k, b scaled with m_i")]
SOUND = 343.0  # [m/s], air at 20 C


def rows_of(root, spec):
    path = os.path.join(root, spec, "table.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        table = json.load(f)
    i = table["names"].index("taper")
    return {r["values"][i]: r for r in table["rows"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("root", help="folder holding the taper_* sweep folders (out/studies)")
    ap.add_argument("--check", help="the rows of scripts/check-tip-speed.py --json (the h/2 speeds)")
    ap.add_argument("--out", default="out/taper.png")
    a = ap.parse_args()
    h2 = {}
    if a.check:
        with open(a.check) as f:
            for r in json.load(f):
                if r.get("objective") != "tip_speed_max":
                    continue  # an L* folder's row
                rule = "mass_scaled" if "mass_scaled" in r["folder"] else "uniform"
                h2[(rule, r["values"][r["names"].index("taper")])] = r
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    print("| taper m_N/m_1 | stiffness rule | peak tip speed [m/s] | at h/2 [m/s] | difference | L* of the L*-optimum [m] |")
    print("|---|---|---|---|---|---|")
    found = False
    for k, (rule, label) in enumerate(RULES):
        speed = rows_of(a.root, f"taper_tip_speed_{rule}")
        lstar = rows_of(a.root, f"taper_l_star_{rule}") or {}
        if speed is None:
            continue
        found = True
        tapers = sorted(speed)
        ok = [t for t in tapers if speed[t]["ok"]]
        left.plot(ok, [speed[t]["tip_speed_max"] for t in ok], "o-", color=f"C{k}", label=label)
        checked = [t for t in ok if (rule, t) in h2 and "speed_h2" in h2[(rule, t)]]
        if checked:
            left.plot(checked, [h2[(rule, t)]["speed_h2"] for t in checked], "x", color=f"C{k}", ms=9,
                      label=f"{label}, re-run at h/2")
        lt = sorted(t for t in lstar if lstar[t]["ok"])
        if lt:
            right.plot(lt, [lstar[t]["L_star"] for t in lt], "o-", color=f"C{k}", label=label)
        for t in tapers:
            c = h2.get((rule, t), {})
            s = f"{speed[t]['tip_speed_max']:.2f}" if speed[t]["ok"] else "failed"
            s2 = f"{c['speed_h2']:.2f}" if "speed_h2" in c else "-"
            d = f"{100 * c['rel_diff']:.3f} %" if "rel_diff" in c else "-"
            L = f"{lstar[t]['L_star']:.4f}" if t in lstar and lstar[t]["ok"] else "-"
            print(f"| {t:.4g} | {rule.replace('_', '-')} | {s} | {s2} | {d} | {L} |")
    if not found:
        print(f"{a.root}: no taper_tip_speed_* table: expected the folders of whip sweep data/sweeps/taper_*.json",
              file=sys.stderr)
        sys.exit(2)
    left.axhline(SOUND, color="k", ls="--", lw=0.8)
    left.text(0.011, SOUND * 1.03, "343 m/s (no air drag in the model)", fontsize=8)
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_xlabel(r"taper ratio $m_N/m_1$ (same length and total mass)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
        ax.grid(True, which="both", lw=0.3)
    left.set_ylabel("peak tip speed [m/s] (movement optimised for it)")
    left.set_title("tip-speed optimum, DIRECT-L 600 evaluations")
    right.set_yscale("log")
    right.set_ylabel(r"$L^*$ [m] (movement optimised for $L^*$)")
    right.set_title(r"$L^*$ optimum, DIRECT-L 300 evaluations")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
