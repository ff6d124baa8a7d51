#!/usr/bin/python3
"""The h/2 check of the tapered-whip study (issue 19, docs/studies.md "Tapered whips and tip speed").

    scripts/check-tip-speed.py out/studies/taper_tip_speed_uniform out/studies/taper_tip_speed_mass_scaled

For every row of each merged sweep folder (DIR/spec.json and DIR/table.json, as `whip sweep`
writes them; optimize points), re-evaluates the optimum with `whip evaluate --objective tip-speed
--json` at the spec's step h and at h/2, with the point's whip (--whip, --taper,
--taper-stiffness) and timing. The value checked is the one the sweep optimised: the peak tip
speed (optimizer.objective tip-speed), else L*. At h it must be the sweep's own (to 1e-9). Prints
one line per row: the swept values, the speed and L* at h and at h/2, and the checked value's
relative difference. A row whose re-evaluation fails (a diverging run: the energy balance or the
|qd| bound, docs/studies.md) or whose values differ by more than --tolerance (default 1 %) fails
the check. With --json FILE, writes the rows there.

With --dt H, the check is at H and H/2 instead (an optimum that fails at the spec's h may
pass one halving further down; the sweep's own value is then not compared).

Exit 0 when every row passes, 1 when any fails, 2 on bad input (a folder without a merged table).
"""
import argparse
import json
import os
import subprocess
import sys

# spec "task" field -> `whip evaluate` flag
TASK_FLAGS = [("task", "--task"), ("whip", "--whip"), ("target_index", "--target-index"), ("movement", "--movement"),
              ("duration", "--duration"), ("t0", "--t0"), ("integrator", "--integrator")]
MODEL_PARAMETERS = {"taper": "--taper", "stiffness": "--stiffness", "damping": "--damping", "mass": "--mass"}


def evaluate(whip, args):
    p = subprocess.run([whip, "evaluate", "--objective", "tip-speed", "--json", *args], capture_output=True, text=True)
    if p.returncode != 0:  # a diverging run exits non-zero with its cause on stderr
        lines = (p.stderr or p.stdout).strip().splitlines()
        return {"ok": False, "message": f"exit {p.returncode}: " + (lines[-1] if lines else "no output")}
    out = json.loads(p.stdout)
    out["ok"] = True
    return out


def check_folder(whip, folder, tolerance, step):
    try:
        with open(os.path.join(folder, "spec.json")) as f:
            spec = json.load(f)
        with open(os.path.join(folder, "table.json")) as f:
            table = json.load(f)
    except (OSError, ValueError) as e:
        print(f"{folder}: {e}: expected a merged sweep folder (whip sweep ... --out {folder})", file=sys.stderr)
        sys.exit(2)
    task = spec["task"]
    base = [flag + "=" + str(task[key]) for key, flag in TASK_FLAGS if key in task]
    if "taper_stiffness" in task:
        base.append("--taper-stiffness=" + task["taper_stiffness"])
    spec_h = float(task.get("dt", 1e-4))
    h = step if step else spec_h
    speed = spec.get("optimizer", {}).get("objective", "L-star") == "tip-speed"
    key = "tip_speed_max" if speed else "L_star"  # what the optimum is reported by
    rows = []
    for r in table["rows"]:
        model = [MODEL_PARAMETERS[n] + "=" + repr(v) for n, v in zip(table["names"], r["values"]) if n in MODEL_PARAMETERS]
        if "taper_stiffness" in task and "taper" not in table["names"]:
            model.append("--taper=1")
        params = "--params=" + ",".join(repr(v) for v in r["params"])
        at_h = evaluate(whip, base + model + [params, f"--dt={h!r}"])
        at_h2 = evaluate(whip, base + model + [params, f"--dt={h / 2!r}"])
        row = {"folder": folder, "names": table["names"], "values": r["values"], "params": r["params"],
               "objective": key, "sweep_value": r.get(key), "ok": bool(r["ok"]) and at_h["ok"] and at_h2["ok"]}
        if row["ok"]:
            row.update(speed_h=at_h["tip_speed_max"], speed_h2=at_h2["tip_speed_max"], L_star_h=at_h["L_star"],
                       L_star_h2=at_h2["L_star"])
            v, v2 = (row["speed_h"], row["speed_h2"]) if speed else (row["L_star_h"], row["L_star_h2"])
            row["rel_diff"] = abs(v2 - v) / v if v > 0 else float("inf")
            # at h the CLI's whip must give the sweep's own number back (the same --taper whip)
            sweep = r.get(key)
            row["reproduces_sweep"] = h != spec_h or (sweep is not None and abs(v - sweep) <= 1e-9 * abs(sweep))
            row["h"] = h
            row["ok"] = row["rel_diff"] <= tolerance and row["reproduces_sweep"]
        else:
            row["message"] = at_h.get("message") or at_h2.get("message") or "the sweep's optimum failed"
        rows.append(row)
        values = " ".join(f"{n}={v:.6g}" for n, v in zip(table["names"], r["values"]))
        if "speed_h" in row:
            print(f"{folder} {values}: |v_tip|max {row['speed_h']:.6f} m/s at h = {h:g}, {row['speed_h2']:.6f} m/s at "
                  f"h/2; L* {row['L_star_h']:.6f} / {row['L_star_h2']:.6f} m; {key} differs by "
                  f"{100 * row['rel_diff']:.3f} %"
                  f"{'' if row['reproduces_sweep'] else '  (not the sweep value ' + str(row['sweep_value']) + ')'}"
                  f"{'' if row['ok'] else '  FAIL'}")
        else:
            print(f"{folder} {values}: FAIL ({row['message']})")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+", help="merged sweep folders (optimize points)")
    ap.add_argument("--whip", default="build/whip", help="the whip binary (default build/whip)")
    ap.add_argument("--tolerance", type=float, default=0.01, help="largest relative difference (default 0.01)")
    ap.add_argument("--json", help="write the rows here")
    ap.add_argument("--dt", type=float, help="check at this step and half of it instead of the spec's h "
                    "(the sweep's value is then not compared)")
    a = ap.parse_args()
    if a.dt is not None and not (a.dt > 0):
        print(f"--dt {a.dt}: expected a number > 0", file=sys.stderr)
        sys.exit(2)
    if not (a.tolerance > 0):
        print(f"--tolerance {a.tolerance}: expected a number > 0", file=sys.stderr)
        sys.exit(2)
    rows = [row for folder in a.folders for row in check_folder(a.whip, folder, a.tolerance, a.dt)]
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=2)
    failed = sum(not r["ok"] for r in rows)
    print(f"{len(rows) - failed} of {len(rows)} optima pass (energy balance, h/2 within {100 * a.tolerance:g} %)")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
