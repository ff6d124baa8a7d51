#!/usr/bin/env python3
"""The equal-budget comparison of the movement families (issue 16, acceptance 2).

Collect: read RUNS/<task>_<family>/run.json (scripts/results-runs.sh: the same
search from scratch for every family of a task), rerun each best point with
`whip evaluate` (at h and at h/2), store them in data/movements/equal_budget.json
and write the table between the equal-budget markers of docs/results.md:
    scripts/results-equal-budget.py [--runs out/results-equal]
Check (ctest results_equal_budget): rerun every stored point, its L* must agree
with the stored one to 1e-9 m, and the table in the markdown file must be the
one this script writes from the data:
    scripts/results-equal-budget.py --check
Rewrite the table from the stored data only (after best_known.json changed):
    scripts/results-equal-budget.py --from-data
Options: --data FILE, --markdown FILE, --whip PATH (default $WHIP_BUILD_DIR/whip, build/whip).
Exit 1 when a check fails, 2 on bad input (a missing run, a run of another budget).
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TASKS = ["short", "medium", "long", "fitted", "t1", "t2", "t3"]
LABEL = {"short": "planar short", "medium": "planar medium", "long": "planar long", "fitted": "planar fitted",
         "t1": "spatial T1", "t2": "spatial T2", "t3": "spatial T3"}
FAMILIES = ["single", "two", "oscillation"]
BEGIN = "<!-- equal-budget:begin (written by scripts/results-equal-budget.py) -->"
END = "<!-- equal-budget:end -->"
DESCRIPTION = ("Equal-budget comparison of the movement families: for each task, the same search from scratch "
               "(DIRECT-L then BOBYQA from its best point, scripts/results-runs.sh) for every family; "
               "scripts/results-equal-budget.py --check reruns every point to 1e-9 m")


def fail(code, msg):
    print(f"results-equal-budget: {msg}", file=sys.stderr)
    sys.exit(code)


def task_args(name, family):
    if name.startswith("t"):
        a = ["--task", "spatial", "--whip", "fitted", "--target-index", name[1:]]
    else:
        a = ["--task", "planar", "--whip", name]
    return a + ["--movement", family]


def evaluate(whip, name, family, params, dt=None):
    cmd = [whip, "evaluate", *task_args(name, family), "--params=" + ",".join(repr(x) for x in params), "--json"]
    if dt:
        cmd += ["--dt", repr(dt)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        fail(1, f"{' '.join(cmd[:8])} ...: exit {r.returncode}: {r.stderr.strip()}")
    return json.loads(r.stdout)


def collect(runs, whip):
    cells = []
    for name in TASKS:
        for family in FAMILIES:
            path = os.path.join(runs, f"{name}_{family}", "run.json")
            if not os.path.exists(path):
                continue
            run = json.load(open(path))
            if run.get("movement") != family:
                fail(2, f"{path}: movement {run.get('movement')!r}, expected {family!r}")
            full = evaluate(whip, name, family, run["params"])
            if abs(full["L_star"] - run["L_star"]) > 1e-12:
                fail(1, f"{path}: rerun L* {full['L_star']} differs from the run's {run['L_star']}")
            polish = run.get("polish") or {}
            cells.append({
                "name": name, "movement": family, "L_star": run["L_star"],
                "L_star_continuous": full["L_star_continuous"],
                "L_star_half_step": evaluate(whip, name, family, run["params"], 5e-5)["L_star"],
                "evaluations": run["evaluations"], "global_algorithm": run["algorithm"],
                "global_evaluations": run["global_evaluations"], "polish_algorithm": polish.get("algorithm", ""),
                "polish_evaluations": run["polish_evaluations"], "best_phase": run["best_phase"],
                "failed_evaluations": run["failed_evaluations"], "wall_s": round(run["wall_s"], 1),
                "params": run["params"]})
    if not cells:
        fail(2, f"{runs}: no <task>_<family>/run.json (run scripts/results-runs.sh first)")
    for name in TASKS:  # the same search for every family: a run that stopped early shows in its evaluations
        counts = sorted({c["evaluations"] for c in cells if c["name"] == name})
        if len(counts) > 1:
            print(f"note: {name}: the families used {counts} evaluations", file=sys.stderr)
    return cells


def fmt_mm(x):
    return f"{1000 * x:.1f} mm"


def best_known():
    """The lowest L* per task in data/movements/best_known.json (any family, any search): (L*, family, evaluations)."""
    out = {}
    for r in json.load(open(os.path.join(ROOT, "data", "movements", "best_known.json")))["results"]:
        name = f"t{r['target']}" if r["task"] == "spatial" else r["whip"]
        if name not in out or r["L_star"] < out[name][0]:
            out[name] = (r["L_star"], r["movement"], r["evaluations"])
    return out


def render(cells):
    by = {(c["name"], c["movement"]): c for c in cells}
    known = best_known()
    out = ["| task | budget (global + polish) | single | two | oscillation | winner | by (over the runner-up) "
           "| winner at h/2 | best known (family, evaluations) |", "|---|---|---|---|---|---|---|---|---|"]
    wins = {f: [] for f in FAMILIES}
    for name in TASKS:
        row = [by.get((name, f)) for f in FAMILIES]
        have = [c for c in row if c]
        if not have:
            continue
        ranked = sorted(have, key=lambda c: c["L_star"])
        w = ranked[0]
        budget = f"{w['global_algorithm']} {w['global_evaluations']} + {w['polish_algorithm']} {w['polish_evaluations']}"
        vals = []
        for c in row:
            if not c:
                vals.append("–")
                continue
            v = f"{c['L_star']:.5f}"
            if c is w and len(have) > 1:
                v = f"**{v}**"
            if c["failed_evaluations"]:
                v += f" ({c['failed_evaluations']} failed)"
            vals.append(v)
        if len(have) > 1:
            r = ranked[1]
            margin = f"{fmt_mm(r['L_star'] - w['L_star'])} ({100 * (r['L_star'] - w['L_star']) / r['L_star']:.0f} %) " \
                     f"over {r['movement']}"
            wins[w["movement"]].append(LABEL[name])
        else:
            margin = "–"
        k = known.get(name)
        kn = f"{k[0]:.5f} ({k[1]}, {k[2]})" if k else "–"
        out.append(f"| {LABEL[name]} | {budget} = {w['evaluations']} | " + " | ".join(vals) +
                   f" | {w['movement']} | {margin} | {w['L_star_half_step']:.5f} | {kn} |")
    out.append("")
    summary = "; ".join(f"`{f}` wins on {len(t)} ({', '.join(t) if t else 'none'})" for f, t in wins.items())
    out.append(f"Wins at equal budget: {summary}.")
    out.append("")
    out.append("| task | movement | L* [m] | L* between steps [m] | L* at h/2 [m] | evaluations (global + polish) "
               "| best from | wall [s] (shared machine) |")
    out.append("|---|---|---|---|---|---|---|---|")
    for c in sorted(cells, key=lambda c: (TASKS.index(c["name"]), FAMILIES.index(c["movement"]))):
        out.append(f"| {LABEL[c['name']]} | {c['movement']} | {c['L_star']:.6f} | {c['L_star_continuous']:.6f} | "
                   f"{c['L_star_half_step']:.6f} | {c['evaluations']} ({c['global_evaluations']} + "
                   f"{c['polish_evaluations']}) | {c['best_phase']} | {c['wall_s']} |")
    return "\n".join(out)


def write_data(path, cells):
    with open(path + ".tmp", "w") as f:
        f.write('{\n  "description": ' + json.dumps(DESCRIPTION) + ',\n  "results": [\n')
        f.write(",\n".join("    " + json.dumps(c) for c in cells))
        f.write("\n  ]\n}\n")
    os.replace(path + ".tmp", path)


def split_markdown(path):
    text = open(path).read()
    if BEGIN not in text or END not in text:
        fail(2, f"{path}: expected the markers {BEGIN} and {END}")
    head, rest = text.split(BEGIN, 1)
    body, tail = rest.split(END, 1)
    return head, body, tail


def check(args):
    cells = json.load(open(args.data))["results"]
    bad = 0
    for c in cells:
        got = evaluate(args.whip, c["name"], c["movement"], c["params"])["L_star"]
        ok = abs(got - c["L_star"]) <= args.tolerance
        bad += not ok
        print(f"{c['name']} {c['movement']}: stored {c['L_star']:.12f} rerun {got:.12f} {'ok' if ok else 'MISMATCH'}")
    _, body, _ = split_markdown(args.markdown)
    if body.strip() != render(cells).strip():
        print(f"{args.markdown}: the equal-budget table differs from the one {args.data} gives "
              "(rerun scripts/results-equal-budget.py)")
        bad += 1
    if bad:
        fail(1, f"{bad} check(s) failed")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--runs", default=os.path.join(ROOT, "out", "results-equal"))
    p.add_argument("--data", default=os.path.join(ROOT, "data", "movements", "equal_budget.json"))
    p.add_argument("--markdown", default=os.path.join(ROOT, "docs", "results.md"))
    p.add_argument("--whip", default=os.path.join(ROOT, os.environ.get("WHIP_BUILD_DIR", "build"), "whip"))
    p.add_argument("--check", action="store_true")
    p.add_argument("--from-data", action="store_true", help="rewrite the table from --data, without the runs")
    p.add_argument("--tolerance", type=float, default=1e-9)
    args = p.parse_args()
    if not os.access(args.whip, os.X_OK):
        fail(2, f"--whip {args.whip}: expected the whip executable")
    if args.check:
        return check(args)
    if args.from_data:
        cells = json.load(open(args.data))["results"]
    else:
        cells = collect(args.runs, args.whip)
        write_data(args.data, cells)
    head, _, tail = split_markdown(args.markdown)
    with open(args.markdown + ".tmp", "w") as f:
        f.write(head + BEGIN + "\n\n" + render(cells) + "\n\n" + END + tail)
    os.replace(args.markdown + ".tmp", args.markdown)
    print(f"{len(cells)} results -> {args.data}, {args.markdown}")


if __name__ == "__main__":
    main()
