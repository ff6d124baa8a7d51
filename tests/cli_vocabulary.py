#!/usr/bin/python3
"""One CLI vocabulary (issue 22): every `whip` command, read through its own --help.

Checks, for every command that `whip --help` lists:
  1. `whip <cmd> --help` exits 0 and lists --help, --json and --quiet; --json and --quiet have the
     one shared help text (apps/cli/output_flags.cpp);
  2. the shared options have one name and one meaning: each option of the model group
     (apps/cli/model_options.cpp) and of the integrator group (apps/cli/integrator_options.cpp)
     has, wherever it appears, the same type and help text as in `whip simulate --help`; a command
     with --whip or --model has every model option; the list options --node-counts and --dampings
     are LISTs everywhere; --target is a point X,Y,Z everywhere; no visible option is spelled the
     old way (--damping-values, --nodes-list, --sweep-nodes, --stiffness-list) or as --*-list / --*-values;
  3. a cheap run of each command that can run in a second prints exactly one JSON object on
     stdout with --json, and nothing on stderr with --quiet.
A few deliberate variants of a shared option are listed in VARIANTS with the reason; the check
fails on any other difference.

Usage: cli_vocabulary.py WHIP
"""
import json
import os
import re
import subprocess
import sys
import tempfile

WHIP = os.path.abspath(sys.argv[1])

MODEL = ["--whip", "--model", "--arm-joints", "--strict", "--nodes", "--length", "--mass", "--stiffness",
         "--damping", "--spatial", "--node-joint", "--node-radius", "--arm", "--shoulder", "--taper", "--taper-stiffness"]
INTEGRATOR = ["--integrator", "--dt", "--rtol", "--atol", "--adams", "--explicit-damping", "--energy-tolerance"]
# (command, option): the help must start with the shared text's first words given here, and why.
VARIANTS = {
    ("fit", "--nodes"): "Number of whip nodes N",          # fit has no model: N of the identified whip
    ("export-mjcf", "--dt"): "MuJoCo timestep h [s]",       # the exported model's step, not ours
}
RETIRED = {"--damping-values", "--nodes-list", "--sweep-nodes", "--stiffness-list"}
LIST_OPTIONS = {"--node-counts", "--dampings"}
QUIET_HELP = "No progress line on stderr (errors and warnings are still printed)"

# Runs of about a second each (None: too long or needs input files; its --help is still checked).
RUNS = {
    "info": ["--whip", "short"],
    "forward": ["--whip", "short", "--q", "0.1,0,0,0,0,0,0,0,0,0", "--qd", "0,0,0,0,0,0,0,0,0,0"],
    "evaluate": ["--task", "planar", "--whip", "short", "--params=-1.312,1.670,1.565,0.000,0.667", "--duration", "1"],
    "optimize": ["--whip", "short", "--evals", "3", "--duration", "0.5"],
    "simulate": ["--nodes", "2", "--length", "0.1", "--mass", "0.1", "--angle", "0.3", "--duration", "0.1"],
    "energy": ["--method", "release", "--node-counts", "1,2", "--duration", "0.2"],
    "integrators": ["--nodes", "2", "--integrators", "rk4,cvode-bdf", "--dts", "1e-3", "--rtols", "1e-6",
                    "--duration", "0.1", "--reference-dt", "1e-4", "--repeats", "1"],
    "landscape": ["--whip", "short", "--ranges", "thesis", "--step", "1", "--duration", "0.3", "--threads", "1"],
    "compare-optimizers": ["--whips", "short", "--algorithms", "esch", "--evals", "2", "--seeds", "1",
                           "--duration", "0.3", "--threads", "1"],
    "modes": ["--nodes", "2", "--length", "0.1", "--mass", "0.02", "--stiffness", "0.05"],
    "fit": ["--frequency", "0.45", "--decay-time", "29.24", "--nodes", "5", "--total-length", "1.8",
            "--total-mass", "0.3"],
    "export-mjcf": ["--whip", "short"],
    "bench": ["--repeats", "1", "--steps", "10", "--aba-calls", "100", "--node-counts", "2"],
    "spectrum": None,      # a 60 s excitation run per damping
    "decay-fit": None,     # the fitted whip released for 60 s
    "crosscheck": None,    # MuJoCo builds only (tests/cli_crosscheck_task.sh)
    "wrist": None,         # a thesis optimum on the wrist arm (tests in test_wrist)
    "results": None,       # every best-known movement (minutes)
    "animate": None,       # needs a trajectory CSV and matplotlib (cli_mjcf_animate.sh)
    "sweep": None,         # needs a spec (cli_sweep.sh)
    "sensitivity": ["--target-index", "4", "--params", "authors", "--vary", "D", "--max-steps", "1", "--duration", "0.5",
                    "--no-plot"],  # the base misses in 0.5 s: one evaluation (cli_authors.py runs the study)
}

failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def run(args, **kw):
    return subprocess.run([WHIP] + args, capture_output=True, text=True, timeout=120, **kw)


def parse_help(text):
    """{option: (type, help)} for every option line of a CLI11 help text."""
    options, last = {}, None
    for line in text.splitlines():
        m = re.match(r"^  (-\S+?)(?: (\S+(?: REQUIRED)?))?\s{2,}(\S.*)$", line)
        if m:
            names, kind, help_text = m.group(1), m.group(2) or "", m.group(3)
            for name in names.split(","):
                if name.startswith("--"):
                    options[name] = [kind.replace(" REQUIRED", ""), help_text]
                    last = name
            continue
        if last and re.match(r"^\s{20,}\S", line):
            options[last][1] += " " + line.strip()
        else:
            last = None
    return {k: tuple(v) for k, v in options.items()}


top = run(["--help"])
if top.returncode != 0:
    sys.exit(f"whip --help: exit {top.returncode}")
commands = re.findall(r"^  ([a-z][a-z-]+)\s{2,}", top.stdout.split("Subcommands:")[1], re.M)
if sorted(commands) != sorted(RUNS):
    fail(f"the commands {sorted(commands)} differ from this test's table {sorted(RUNS)}: add the new one to RUNS")

helps = {}
for cmd in commands:
    h = run([cmd, "--help"])
    if h.returncode != 0:
        fail(f"whip {cmd} --help: exit {h.returncode}")
        continue
    helps[cmd] = parse_help(h.stdout)

canonical = helps.get("simulate", {})
for name in MODEL + INTEGRATOR:
    if name not in canonical:
        fail(f"whip simulate --help lacks the shared option {name}")

for cmd, opts in helps.items():
    for flag in ("--help", "--json", "--quiet"):
        if flag not in opts:
            fail(f"whip {cmd}: no {flag}")
    if "--json" in opts and not opts["--json"][1].startswith("Print one JSON object"):
        fail(f"whip {cmd} --json: help '{opts['--json'][1]}' is not the shared 'Print one JSON object ...'")
    if "--quiet" in opts and opts["--quiet"][1] != QUIET_HELP:
        fail(f"whip {cmd} --quiet: help '{opts['--quiet'][1]}', expected '{QUIET_HELP}'")
    if "--whip" in opts or "--model" in opts:
        missing = [m for m in MODEL if m not in opts]
        if missing:
            fail(f"whip {cmd} takes a model but lacks {', '.join(missing)}")
    for name, (kind, help_text) in opts.items():
        if name in RETIRED or name.endswith("-list") or name.endswith("-values"):
            fail(f"whip {cmd}: visible option {name} (a list option is a plural: --node-counts, --dampings)")
        if name in canonical and (name in MODEL or name in INTEGRATOR):
            variant = VARIANTS.get((cmd, name))
            if variant:
                if not help_text.startswith(variant):
                    fail(f"whip {cmd} {name}: help '{help_text}' does not start with '{variant}'")
            elif (kind, help_text) != canonical[name]:
                fail(f"whip {cmd} {name}: '{kind} {help_text}' differs from the shared '{' '.join(canonical[name])}'")
        if name in LIST_OPTIONS and kind != "LIST":
            fail(f"whip {cmd} {name}: type '{kind}', expected LIST")
        if name == "--node-counts" and "A:B" not in help_text:
            fail(f"whip {cmd} --node-counts: help does not say it takes N or A:B items")
        if name == "--target" and kind != "X,Y,Z":
            fail(f"whip {cmd} --target: type '{kind}', expected the point X,Y,Z")

with tempfile.TemporaryDirectory() as tmp:
    ran = 0
    for cmd, args in RUNS.items():
        if args is None or cmd not in helps:
            continue
        r = run([cmd] + args + ["--json", "--quiet"], cwd=tmp)
        ran += 1
        if r.returncode != 0:
            fail(f"whip {cmd} {' '.join(args)} --json --quiet: exit {r.returncode}: {r.stderr.strip()[:200]}")
            continue
        try:
            json.loads(r.stdout)
        except ValueError as e:
            fail(f"whip {cmd} --json: stdout is not one JSON object ({e}): {r.stdout[:120]!r}")
        if r.stderr:
            fail(f"whip {cmd} --quiet: stderr not empty: {r.stderr[:200]!r}")

print(f"{len(helps)} commands' --help read, {ran} cheap --json --quiet runs; {len(failures)} failure(s)")
sys.exit(1 if failures else 0)
