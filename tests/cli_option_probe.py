#!/usr/bin/env python3
"""Every option of every command, given the values a careless user types (issue 33).

    cli_option_probe.py WHIP [--jobs N] [--only CMD,...] [--report FILE]

Each command has a cheap base invocation that succeeds (exit 0). For each option
that takes a value, the probe replaces (or appends) it with each bad value:
numbers get "", nan, inf, -1, 1e308, 4.9e-324 and abc; lists get "", nan, "1,,2",
"1,abc" and a 60,000-number list (the largest one argument can hold); paths get "", a missing parent, a folder, a
FIFO and /dev/full. Every outcome must be one of
  - exit 2 with exactly one stderr line `whip: error: ...` of at most 300
    characters that names the option (its flag) or the value;
  - exit 0, but only where the value is meaningful for that option (the ACCEPTS
    table below: -1 for an angle, 1e308 for a threshold, ...);
and never a crash, a hang (30 s), exit 1/3/4 or a NaN printed on stdout.
Run by ctest as cli_option_probe; prints one line per failure and exits 1 if any.
"""
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys
import tempfile

from cli_option_probe_table import ACCEPTS, BASES, DIVERGES, LONG_RUNS, NAMED_BY_CONTEXT, setup_folder

NUMBER_TYPES = {"X", "FLOAT", "INT", "UINT", "N", "K", "H", "F", "TAU", "L", "M"}
LIST_TYPES = {"LIST", "X,Y,Z", "A,B", "A,B,...", "LIST|thesis", "LIST|authors|thesis"}
PATH_TYPES = {"FILE", "FILE.csv", "FILE.xml", "FILE.png", "DIR", "thesis|FILE"}
NUMBER_VALUES = ["", "nan", "inf", "-1", "1e308", "4.9e-324", "abc"]
LIST_VALUES = ["", "nan", "1,,2", "1,abc", ",".join(["1"] * 60000)]
PATH_VALUES = ["", "nodir/x", ".", "fifo", "/dev/full"]
OPTION_LINE = re.compile(r"^\s+(?:-[a-z],)?(--[a-z0-9-]+) ([A-Za-z0-9:|,._-]+)")


def options_of(whip, command):
    text = subprocess.run([whip, command, "--help"], capture_output=True, text=True).stdout
    found = []
    for line in text.splitlines():
        match = OPTION_LINE.match(line)
        if match:
            found.append((match.group(1), match.group(2).rstrip(":")))
    return found


def values_for(kind):
    if kind in NUMBER_TYPES:
        return NUMBER_VALUES
    if kind in LIST_TYPES:
        return LIST_VALUES
    if kind in PATH_TYPES:
        return PATH_VALUES
    return ["", "abc"]  # a word option (NAME, KIND, TEXT, RULE, thesis|symmetric, ...)


def with_option(base, flag, value):
    args = list(base)
    if flag in args:
        index = args.index(flag)
        return args[:index + 1] + [value] + args[index + 2:]
    for index, arg in enumerate(args):
        if arg.startswith(flag + "="):
            return args[:index] + [flag, value] + args[index + 1:]
    return args + [flag, value]


def verdict(command, flag, value, completed):
    """None when the outcome is acceptable, else the reason."""
    code = completed.returncode
    lines = [line for line in completed.stderr.splitlines() if line.strip()]
    shown = value if len(value) < 40 else value[:20] + "..."
    if code == 0:
        if (command, flag, value) in ACCEPTS or ("*", flag, value) in ACCEPTS:
            return None
        if "nan" in completed.stdout.lower().split():
            return f"exit 0 and NaN on stdout for {flag} {shown!r}"
        return f"exit 0: {flag} {shown!r} accepted"
    if code == 3 and (command, flag, value) in DIVERGES:
        return None
    if code != 2:
        tail = lines[-1][:160] if lines else ""
        return f"exit {code} for {flag} {shown!r}: {tail}"
    errors = [line for line in lines if line.startswith("whip: error:")]
    if len(errors) != 1 or len(lines) > 2:
        return f"{len(lines)} stderr lines for {flag} {shown!r}: {lines[:3]}"
    line = errors[0]
    if len(line) > 300:
        return f"error line of {len(line)} characters for {flag} {shown!r}"
    named = flag in line or names_value(line, value) or (command, flag) in NAMED_BY_CONTEXT
    if not named:
        return f"error does not name {flag}: {line}"
    return None


NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def names_value(line, value):
    """The value itself, or a number equal to it as printed (1e+308 for 1e308)."""
    if not value:
        return False
    if value in line:
        return True
    try:
        wanted = float(value)
    except ValueError:
        return False
    return any(float(token) == wanted for token in NUMBER.findall(line))


def run_case(whip, command, base, flag, value):
    folder = tempfile.mkdtemp(prefix="whip-probe-")
    try:
        setup_folder(folder, whip)
        args = with_option(base, flag, value)
        try:
            completed = subprocess.run([whip, *args], cwd=folder, capture_output=True, text=True, timeout=30,
                                       stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            if (command, flag, value) in LONG_RUNS:
                return None
            return f"{command}: hang (30 s) for {flag} {value[:20]!r}"
        reason = verdict(command, flag, value, completed)
        return f"{command}: {reason}" if reason else None
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def main():
    whip = os.path.abspath(sys.argv[1])
    jobs = int(sys.argv[sys.argv.index("--jobs") + 1]) if "--jobs" in sys.argv else 2
    only = sys.argv[sys.argv.index("--only") + 1].split(",") if "--only" in sys.argv else None
    # --stride K: every K-th case only (the sanitizer build, where each run is ~20x slower).
    stride = int(sys.argv[sys.argv.index("--stride") + 1]) if "--stride" in sys.argv else 1
    cases = []
    for command, base in BASES.items():
        if only and command not in only:
            continue
        for flag, kind in options_of(whip, command):
            for value in values_for(kind):
                cases.append((command, base, flag, value))
    cases = cases[::stride]
    failures = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for reason in pool.map(lambda c: run_case(whip, *c), cases):
            if reason:
                failures.append(reason)
                print(reason, flush=True)
    print(f"{len(cases)} cases, {len(failures)} mishandled")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
