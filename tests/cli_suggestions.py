#!/usr/bin/python3
"""The command line's help on mistakes (ctest cli_suggestions): a misspelt command or option names the
nearest known one ("did you mean"), a value that does not convert names the type that was expected,
each is one line on stderr with exit 2 that points at the command's own --help, and evaluate's old
option names (--trajectory, --trajectory-rate) still work as aliases of --out and --sample-rate.

    tests/cli_suggestions.py WHIP
"""
import os
import subprocess
import sys
import tempfile

WHIP = sys.argv[1]
FITTED = ["--task", "planar", "--whip", "fitted", "--params=-1.367,0.015,1.571,0.054,0.810", "--duration", "0.3"]
failures = []


def error_line(args, *expected):
    p = subprocess.run([WHIP, *args], capture_output=True, text=True)
    lines = p.stderr.splitlines()
    ok = p.returncode == 2 and len(lines) == 1 and all(e in lines[0] for e in expected)
    if not ok:
        failures.append(f"whip {' '.join(args)}: exit {p.returncode}, stderr {p.stderr!r}; expected exit 2 and one "
                        f"line containing {expected}")


error_line(["optimze"], "command 'optimze' is unknown", "did you mean 'optimize'?", "run 'whip --help'")
error_line(["animte", "x.csv"], "did you mean 'animate'?")
error_line(["optimize", "--evlas", "10"], "option '--evlas' is unknown to 'whip optimize'", "did you mean '--evals'?",
           "(run 'whip optimize --help')")
error_line(["evaluate", *FITTED, "--duratoin", "2"], "did you mean '--duration'?", "(run 'whip evaluate --help')")
error_line(["evaluate", *FITTED, "--sample-rat=5"], "did you mean '--sample-rate'?")
error_line(["optimize", "--evals", "abc"], "--evals abc: expected an integer", "(run 'whip optimize --help')")
error_line(["optimize", "--evals", "1.5"], "--evals 1.5: expected an integer")
# A number option of the whip's own parser (parse_number) names the option, the value and the type too.
error_line(["evaluate", *FITTED, "--sample-rate", "fast"], "--sample-rate 'fast' is not a number: expected a finite number")
error_line(["animate", "x.csv"], "--out is required", "(run 'whip animate --help')")
error_line(["optimize", "--zzzzzzzz"], "option '--zzzzzzzz' is unknown to 'whip optimize'", "(run 'whip optimize --help')")
p = subprocess.run([WHIP, "optimize", "--zzzzzzzz"], capture_output=True, text=True)
if "did you mean" in p.stderr:
    failures.append(f"--zzzzzzzz is far from every option, yet: {p.stderr!r}")

with tempfile.TemporaryDirectory() as d:
    new, old = os.path.join(d, "new.csv"), os.path.join(d, "old.csv")
    a = subprocess.run([WHIP, "evaluate", *FITTED, "--out", new, "--sample-rate", "50"], capture_output=True, text=True)
    b = subprocess.run([WHIP, "evaluate", *FITTED, "--trajectory", old, "--trajectory-rate", "50"], capture_output=True,
                       text=True)
    if a.returncode or b.returncode:
        failures.append(f"evaluate --out / --trajectory: exit {a.returncode} / {b.returncode}: {a.stderr}{b.stderr}")
    else:
        rows = [[line for line in open(f) if not line.startswith("#")] for f in (new, old)]
        if rows[0] != rows[1] or len(rows[0]) != 1 + 16:  # header + 0.3 s x 50 Hz + 1 samples
            failures.append(f"--out/--sample-rate and the old --trajectory/--trajectory-rate differ "
                            f"({len(rows[0])} and {len(rows[1])} lines)")
help_text = subprocess.run([WHIP, "evaluate", "--help"], capture_output=True, text=True).stdout
if "--trajectory" in help_text or "--sample-rate" not in help_text:
    failures.append("evaluate --help: expected --out and --sample-rate, and the old names hidden")

for f in failures:
    print("FAIL:", f)
print("cli_suggestions:", "ok" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
