#!/usr/bin/python3
"""The golden-output record (issue 12): the documented example commands give the same answers.

tests/golden/commands.json lists the example commands of README.md and docs/*.md that print JSON
(cut short with documented options where they run long). tests/golden/<name>.json holds, for each,
the exact command line and the JSON it printed when recorded. This script reruns every command with
the given `whip` and compares the output with the record: the same keys, the same list lengths, the
same strings, and the same numbers to every printed digit (the JSON is printed with round-trip
precision, so this is exact equality of the doubles), except the timing keys below.

This is a regression lock: the recorded values are the program's own output. The independent evidence
(closed forms, the thesis's tables, MuJoCo) is in the Catch2 tests and docs/.

Usage:
  check_golden.py WHIP [--mujoco 0|1] [--only NAME,...]    compare (exit 1 on any difference)
  check_golden.py WHIP --update [--only NAME,...]          re-record (say why in the commit)

Recorded with the `whip` of main ec5b072 (issues 11, 14, 16 and 21 landed, before the studies move),
and unchanged by the move: the studies library and the thin CLI give the same keys and values.
The provenance object's date, git_describe and command line name the run, not the result, and are
not compared; its version and settings_hash are.

Outputs a later issue may change on purpose (re-record them with --update in that issue, and say so):
  - issue 13 (one run loop, one error model): simulate, energy, integrators and the task commands
    may gain keys (a divergence report); the numbers must not move. Done: the task's settings
    text gained the divergence policy (energy_tolerance, balance_interval), so the six task
    records (evaluate_*, optimize_*) were re-recorded for their settings_hash alone; every
    number, L* and best point included, is unchanged: no evaluation of these runs fails under
    the new energy-balance check;
  - issue 15 (direction node): info may gain a node_joint key; hinge2 models keep every value;
  - issue 22 (one CLI vocabulary): renamed options change the recorded command lines; re-record
    with the new spelling and check that the outputs are unchanged.
  - issue 19 (tip-speed objective): evaluate gained objective, tip_speed_max and t_tip_speed_max,
    optimize gained objective; the four evaluate_* and two optimize_* records were re-recorded
    for those keys alone (every other value, settings_hash included, unchanged: the L* objective
    adds nothing to the settings text). Independent evidence for the new numbers: the Catch2 test
    test_tip_speed.cpp (trajectory CSV's body-velocity tip speeds).
  - issue 34 (the converged task): evaluate gained the key accuracy ("thesis" in every record);
    the evaluate_* records were re-recorded for that key alone (every other value, settings_hash
    included, unchanged: the thesis accuracy adds nothing to the settings text).
  - issue 32 (one serialisation per result): every JSON output gained the top-level key
    schema_version (core/io/provenance.hpp). It is not part of the records: this script checks it
    apart, on every output of a command that succeeds (present, and equal to SCHEMA_VERSION below),
    and strips it before the comparison and before --update writes a record. The evaluation is
    now serialised once (optimize/result_json.hpp), so evaluate and optimize gained its keys ok,
    message, cause and failure_time (optimize also tip_at_min and steps): the four evaluate_* and
    two optimize_* records were re-recorded for those keys alone, after a comparison of the old
    and new records that found no other difference (every number and settings_hash unchanged).
  - issue 36 (batch-parallel search): optimize gained the key threads (1 in every record); the two
    optimize_* records were re-recorded for that key alone (every other value, settings_hash
    included, unchanged: an NLopt algorithm's settings text is as before).
"""
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))

# Keys whose values are timings (or depend on them) and are not compared; their presence is.
TIMING_KEYS = {
    "wall_s",                         # every command: wall-clock seconds
    "speedup",                        # crosscheck, bench: a ratio of timings
    "evaluations_per_s",              # landscape
    "thread_seconds_per_evaluation",  # landscape: CPU seconds per evaluation
    "seconds_per_evaluation",         # optimize
    "cpu_s",                          # CPU seconds, wherever reported
    "repeats",                        # integrators: timed repeats stop after 1 s of runs
    "cheapest",                       # integrators: per scheme, the run reaching the target in the least wall time
    "best",                           # integrators: the cheapest of those, by wall time
}
# Keys of the provenance object that name the run, not the result: the date, the
# build's git describe and the command line (which holds the binary's path).
# Its version and settings_hash are compared.
RUN_KEYS = {"date", "git_describe", "command"}
# The outputs' layout version (core/io/provenance.hpp: schema_version), checked apart from the records.
SCHEMA_VERSION = 1
TIMING_PATTERNS = [re.compile(p) for p in (r".*_us$", r"^us_.*", r"^step_us.*", r".*_us_.*")]


def is_timing(key):
    return key in TIMING_KEYS or any(p.match(key) for p in TIMING_PATTERNS)


def compare(expected, actual, path, diffs):
    if isinstance(expected, dict) and isinstance(actual, dict):
        for k in sorted(set(expected) | set(actual)):
            where = f"{path}.{k}"
            if k not in actual:
                diffs.append(f"{where}: missing (recorded {json.dumps(expected[k])[:80]})")
            elif k not in expected:
                diffs.append(f"{where}: new key (value {json.dumps(actual[k])[:80]})")
            elif is_timing(k) or (path.endswith(".provenance") and k in RUN_KEYS):
                continue
            else:
                compare(expected[k], actual[k], where, diffs)
        return
    if isinstance(expected, list) and isinstance(actual, list):
        if len(expected) != len(actual):
            diffs.append(f"{path}: {len(actual)} items, recorded {len(expected)}")
            return
        for i, (e, a) in enumerate(zip(expected, actual)):
            compare(e, a, f"{path}[{i}]", diffs)
        return
    numbers = (int, float)
    if isinstance(expected, bool) or isinstance(actual, bool):
        same = expected is actual
    elif isinstance(expected, numbers) and isinstance(actual, numbers):
        same = float(expected) == float(actual)
    else:
        same = expected == actual
    if not same:
        diffs.append(f"{path}: {json.dumps(actual)[:100]}, recorded {json.dumps(expected)[:100]}")


def take_schema_version(out, diffs):
    """The output without its top-level schema_version, which must be SCHEMA_VERSION (issue 32)."""
    if out.get("schema_version") != SCHEMA_VERSION:
        diffs.append(f"$.schema_version: {json.dumps(out.get('schema_version'))}, expected {SCHEMA_VERSION}")
    return {k: v for k, v in out.items() if k != "schema_version"}


def unroot(value, root):
    """The temporary directory written back as $OUT, so that paths compare."""
    if isinstance(value, dict):
        return {k: unroot(v, root) for k, v in value.items()}
    if isinstance(value, list):
        return [unroot(v, root) for v in value]
    if isinstance(value, str):
        return value.replace(root, "$OUT")
    return value


def run(whip, args, root, expect_exit=0):
    """The command's JSON output; for a command expected to fail, its exit code and one-line stderr."""
    argv = [whip] + [a.replace("$OUT", root) for a in args]
    p = subprocess.run(argv, capture_output=True, text=True, timeout=300)
    if p.returncode != expect_exit:
        raise RuntimeError(f"exit {p.returncode}, expected {expect_exit}: {p.stderr.strip()}")
    if expect_exit != 0:
        return {"exit": p.returncode, "stderr": unroot(p.stderr.strip(), root)}
    return unroot(json.loads(p.stdout), root)


def main():
    argv = sys.argv[1:]
    if not argv:
        print(__doc__)
        return 2
    whip = argv[0]
    update = "--update" in argv
    mujoco = "1"
    only = None
    if "--mujoco" in argv:
        mujoco = argv[argv.index("--mujoco") + 1]
    if "--only" in argv:
        only = set(argv[argv.index("--only") + 1].split(","))
    with open(os.path.join(HERE, "commands.json")) as f:
        commands = json.load(f)["commands"]
    failures = 0
    # One $OUT for the whole run: a command may read what an earlier one wrote.
    tmp = tempfile.TemporaryDirectory(prefix="whip_golden_")
    root = tmp.name
    for c in commands:
        name = c["name"]
        if only and name not in only:
            continue
        if c.get("needs") == "mujoco" and mujoco != "1":
            print(f"SKIPPED {name}: needs the MuJoCo bridge, which this build does not have")
            continue
        record_path = os.path.join(HERE, name + ".json")
        line = "whip " + " ".join(c["args"])
        try:
            out = run(whip, c["args"], root, c.get("expect_exit", 0))
        except Exception as e:  # noqa: BLE001 - report and go on
            print(f"FAILED  {name}: {line}: {e}")
            failures += 1
            continue
        schema_diffs = []
        if c.get("expect_exit", 0) == 0:  # a command expected to fail gives its exit code and message, no JSON
            out = take_schema_version(out, schema_diffs)
        if update:
            with open(record_path, "w") as f:
                json.dump({"command": line, "doc": c.get("doc", ""), "cut": c.get("cut", ""), "output": out}, f,
                          indent=1, sort_keys=True)
                f.write("\n")
            print(f"RECORDED {name}")
            continue
        if not os.path.exists(record_path):
            print(f"FAILED  {name}: no record {record_path} (run with --update)")
            failures += 1
            continue
        with open(record_path) as f:
            record = json.load(f)
        diffs = schema_diffs
        if record["command"] != line:
            diffs.append(f"command line changed: recorded '{record['command']}'")
        compare(record["output"], out, "$", diffs)
        if diffs:
            failures += 1
            print(f"FAILED  {name}: {line}")
            for d in diffs[:20]:
                print(f"    {d}")
            if len(diffs) > 20:
                print(f"    ... {len(diffs) - 20} more")
        else:
            print(f"ok      {name}")
    tmp.cleanup()
    if failures:
        print(f"{failures} command(s) differ from the record (tests/golden/)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
