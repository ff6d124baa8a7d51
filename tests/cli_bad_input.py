#!/usr/bin/env python3
"""Bad input everywhere (issue 23, item 4), run by ctest: cli_bad_input.py WHIP.

Each case runs `whip ARGS` in a fresh folder and asserts
  - the exit code of the exit-code table (2 bad input, 3 numerical failure),
  - exactly one stderr line, starting `whip: error:` and naming the value,
  - no output file left behind (the case's --out / --trajectory paths).
The cases that used to crash (SIGSEGV), run out of memory or hang are marked
`budget`: they are refused up front by the size budget (core/size_budget.hpp);
their time is printed (each well under a second when the machine is idle), but
not asserted, since a timed test would fail on a loaded machine.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

WHIP = os.path.abspath(sys.argv[1])
SHORT = ["--whip", "short"]
UNIFORM = ["--nodes", "3", "--length", "0.1", "--mass", "0.1"]
FITTED_PARAMS = "--params=-1.367,0.015,1.571,0.054,0.810"
PLANAR = ["evaluate", "--task", "planar", "--whip", "fitted", FITTED_PARAMS]

# Model files written into each case's folder (name -> bytes).
MODEL_FILES = {
    "malformed.json": b'{"whip": {"nodes": 3, "length": 0.1,, "mass": 0.1}}',
    "truncated.json": b'{"whip": {"nodes": 3, "length": 0.1, "ma',
    "binary.json": bytes(range(256)) * 4,
    "nested.json": b"[" * 100000 + b"]" * 100000,
    "spatial_string.json": b'{"whip": {"nodes": 3, "length": 0.1, "mass": 0.1, "spatial": "yes"}}',
    "nodes_string.json": b'{"whip": {"nodes": "3", "length": 0.1, "mass": 0.1}}',
    "nodes_wrap.json": b'{"whip": {"nodes": 4294967299, "length": 0.1, "mass": 0.1}}',
    "nodes_huge.json": b'{"whip": {"nodes": 200000, "length": 0.1, "mass": 0.1}}',
    "nodes_zero.json": b'{"whip": {"nodes": 0, "length": 0.1, "mass": 0.1}}',
    "nodes_negative.json": b'{"whip": {"nodes": -3, "length": 0.1, "mass": 0.1}}',
    "nodes_float.json": b'{"whip": {"nodes": 3.5, "length": 0.1, "mass": 0.1}}',
    "missing_mass.json": b'{"whip": {"nodes": 3, "length": 0.1}}',
    "missing_whip.json": b'{"nodes": 3}',
    "wrong_length.json": b'{"whip": {"nodes": 3, "length": [0.1, 0.1], "mass": 0.1}}',
    "negative_mass.json": b'{"whip": {"nodes": 2, "length": 0.1, "mass": [0.1, -0.1]}}',
    "huge_length.json": b'{"whip": {"nodes": 2, "length": 1e308, "mass": 0.1}}',
    "out_of_range.json": b'{"whip": {"nodes": 2, "length": 2e308, "mass": 0.1}}',
    "arm_number.json": b'{"whip": {"nodes": 2, "length": 0.1, "mass": 0.1}, "arm": 3}',
    "joint_unknown.json": b'{"whip": {"nodes": 2, "length": 0.1, "mass": 0.1, "node_joint": "ball"}}',
    "empty.json": b"",
    "plain.txt": b"nodes 3\n",
    "misspelt.json": b'{"whip": {"nodes": 3, "length": 0.1, "mass": 0.1, "stifness": 0.2}}',
    "top_key.json": b'{"whip": {"nodes": 3, "length": 0.1, "mass": 0.1}, "arms": "planar"}',
    "duplicate.json": b'{"whip": {"nodes": 3, "length": 0.1, "mass": 0.1, "mass": 0.2}}',
    "denormal.json": b'{"whip": {"nodes": 3, "length": 0.1, "mass": 1e-320}}',
    "bad.xml": b"<mujoco><worldbody><body name='a'><joint type='hinge'/></body>",
}

# (name, args, exit code, text the error line must hold, output paths that must not exist, budget)
CASES = []


def case(name, args, text, code=2, outputs=(), budget=False):
    CASES.append((name, args, code, text, outputs, budget))


# ---- the commands that crashed, ran out of memory or hung (the list) ----
case("simulate duration 1e308", ["simulate", *SHORT, "--duration", "1e308"], "duration", budget=True)
case("simulate duration 1e20", ["simulate", *UNIFORM, "--duration", "1e20"], "1e+20", budget=True)
case("simulate sample-rate 1e308", ["simulate", *SHORT, "--duration", "1", "--sample-rate", "1e308"], "samples",
     budget=True)
case("integrators sample-rate 1e308", ["integrators", "--sample-rate", "1e308"], "sample", budget=True)
case("integrators duration 1e308", ["integrators", "--duration", "1e308"], "duration", budget=True)
case("simulate dt 1e-300", ["simulate", *SHORT, "--duration", "1", "--dt", "1e-300"], "1e-300", budget=True)
case("evaluate duration 1e308", [*PLANAR, "--duration", "1e308"], "1e+308", budget=True)
case("simulate 2000 nodes, 1e4 samples/s for 1000 s",
     ["simulate", "--nodes", "2000", "--length", "0.01", "--mass", "0.01", "--sample-rate", "1e4", "--duration",
      "1000", "--out", "sim.csv"], "the trajectory", outputs=["sim.csv"], budget=True)
case("modes 100000 nodes", ["modes", "--nodes", "100000", "--length", "0.01", "--mass", "0.01"], "100000",
     budget=True)
case("modes 5000 nodes", ["modes", "--nodes", "5000", "--length", "0.01", "--mass", "0.01"], "5000", budget=True)
case("simulate 100000 nodes", ["simulate", "--nodes", "100000", "--length", "0.01", "--mass", "0.01", "--duration", "1"],
     "mass matrix", budget=True)
case("model file nodes 4294967299", ["info", "--model", "nodes_wrap.json"], "4294967299")
case("model file nodes 200000", ["info", "--model", "nodes_huge.json"], "200000")
case("model file type error names the key", ["info", "--model", "spatial_string.json"], "whip.spatial")
case("energy --out a regular file",
     ["energy", "--method", "release", "--node-counts", "2", "--duration", "0.1", "--out", "regular"], "regular")
case("--bogus before a command", ["--bogus"], "--bogus")
case("length 1e308", ["simulate", "--nodes", "3", "--length", "1e308", "--mass", "0.1", "--duration", "1"], "length")

# ---- commands, options and values ----
case("no command", [], "no command")
case("unknown command", ["simulat"], "simulat")
case("unknown option", ["simulate", *SHORT, "--duration", "1", "--durration", "1"], "--durration")
case("missing value", ["simulate", *SHORT, "--duration"], "--duration")
case("not a number", ["simulate", *SHORT, "--duration", "abc"], "abc")
case("NaN duration", ["simulate", *SHORT, "--duration", "nan"], "nan")
case("inf duration", ["simulate", *SHORT, "--duration", "inf"], "inf")
case("negative duration", ["simulate", *SHORT, "--duration", "-1"], "-1")
case("zero sample rate", ["simulate", *SHORT, "--duration", "1", "--sample-rate", "0"], "sample rate")
case("NaN sample rate", ["simulate", *SHORT, "--sample-rate", "nan"], "nan")
case("sample rate -1e-300", ["simulate", *SHORT, "--duration", "1", "--sample-rate", "-1e-300", "--out", "s.csv"],
     "-1e-300", outputs=["s.csv"])
case("zero dt", ["simulate", *SHORT, "--duration", "1", "--dt", "0"], "dt")
case("negative dt", ["simulate", *SHORT, "--duration", "1", "--dt", "-1e-4"], "dt")
case("inf dt", ["simulate", *SHORT, "--dt", "inf"], "inf")
case("dt > duration", ["simulate", *SHORT, "--duration", "0.1", "--dt", "1", "--out", "s.csv"], "dt",
     outputs=["s.csv"])
case("unknown integrator", ["simulate", *SHORT, "--duration", "1", "--integrator", "euler"], "euler")
case("rtol 0", ["simulate", *SHORT, "--duration", "1", "--integrator", "cvode", "--rtol", "0"], "rtol")
case("nodes 0", ["simulate", "--nodes", "0", "--length", "0.1", "--mass", "0.1"], "--nodes 0")
case("nodes negative", ["simulate", "--nodes", "-5", "--length", "0.1", "--mass", "0.1"], "-5")
case("nodes 4294967299", ["simulate", "--nodes", "4294967299", "--length", "0.1", "--mass", "0.1"], "4294967299")
case("nodes 1e308", ["info", "--nodes", "1e308", "--length", "0.1", "--mass", "0.1"], "1e308")
case("nodes 100001", ["info", "--nodes", "100001", "--length", "0.1", "--mass", "0.1"], "100001")
case("length 0", ["simulate", "--nodes", "3", "--length", "0", "--mass", "0.1", "--duration", "1"], "--length")
case("mass negative", ["simulate", "--nodes", "3", "--length", "0.1", "--mass", "-0.1", "--duration", "1"], "--mass")
case("mass 1e-300 is fine but 1e308 is not", ["info", "--nodes", "3", "--length", "0.1", "--mass", "1e308"], "mass")
case("missing mass", ["simulate", "--nodes", "3", "--length", "0.1", "--duration", "1"], "--mass")
case("taper 0", ["info", "--whip", "fitted", "--taper", "0"], "--taper 0: expected")
case("taper rule unknown", ["info", "--whip", "fitted", "--taper", "0.1", "--taper-stiffness", "soft"],
     "--taper-stiffness soft: expected uniform or mass-scaled")
case("taper rule without taper", ["info", "--whip", "fitted", "--taper-stiffness", "uniform"], "without --taper")
case("unknown preset", ["info", "--whip", "shrot"], "shrot")
case("preset and model file", ["info", "--whip", "short", "--model", "x.json"], "--whip and --model")
case("model file missing", ["info", "--model", "absent.json"], "absent.json")
case("model file malformed", ["info", "--model", "malformed.json"], "malformed.json")
case("model file truncated", ["info", "--model", "truncated.json"], "truncated.json")
case("model file binary", ["info", "--model", "binary.json"], "binary.json")
case("model file deeply nested", ["info", "--model", "nested.json"], "nested.json")
case("model file empty", ["info", "--model", "empty.json"], "empty.json")
case("model file nodes a string", ["info", "--model", "nodes_string.json"], "whip.nodes")
case("model file nodes 0", ["info", "--model", "nodes_zero.json"], "whip.nodes")
case("model file nodes negative", ["info", "--model", "nodes_negative.json"], "-3")
case("model file nodes 3.5", ["info", "--model", "nodes_float.json"], "whip.nodes")
case("model file missing mass", ["info", "--model", "missing_mass.json"], "whip.mass")
case("model file without whip", ["info", "--model", "missing_whip.json"], "whip")
case("model file list of the wrong length", ["info", "--model", "wrong_length.json"], "whip.length")
case("model file negative mass", ["info", "--model", "negative_mass.json"], "mass")
case("model file length 1e308", ["info", "--model", "huge_length.json"], "length")
case("model file number out of range", ["info", "--model", "out_of_range.json"], "out_of_range.json")
case("model file arm a number", ["info", "--model", "arm_number.json"], "arm")
case("model file unknown node joint", ["info", "--model", "joint_unknown.json"], "ball")
case("MJCF truncated", ["info", "--model", "bad.xml"], "bad.xml")
case("--arm-joints without MJCF", ["info", *SHORT, "--arm-joints", "2"], "--arm-joints")
case("unknown arm", ["info", *SHORT, "--arm", "left"], "left")
case("unknown node joint", ["info", *SHORT, "--node-joint", "ball"], "ball")
case("conflicting arm and spatial", ["info", *SHORT, "--arm", "planar", "--spatial"], "--arm planar")
case("unknown shoulder", ["info", "--whip", "fitted", "--arm", "spatial", "--shoulder", "knee"], "knee")
case("ball shoulder on the planar task", [*PLANAR, "--shoulder", "ball"], "--shoulder ball")
case("ball shoulder without an arm", ["info", *SHORT, "--shoulder", "ball"], "--shoulder")
case("ball shoulder with the symplectic scheme", ["evaluate", "--task", "spatial", "--shoulder", "ball", "--params",
     "thesis", "--integrator", "symplectic"], "ball joint")
case("forward --q wrong length", ["forward", *SHORT, "--q", "0.1,0.2"], "--q")
case("forward --q empty", ["forward", *SHORT, "--q", ""], "--q")
case("forward --qd not a number", ["forward", *SHORT, "--q", "0,0,0,0,0,0,0,0,0,0", "--qd", "0,x,0,0,0,0,0,0,0,0"], "'x'")
case("simulate --q wrong length", ["simulate", *SHORT, "--duration", "1", "--q", "1,2,3"], "--q")
case("evaluate params wrong length", ["evaluate", "--task", "planar", "--whip", "fitted", "--params", "1,2"],
     "--params")
case("evaluate unknown task", ["evaluate", "--task", "planer", "--whip", "fitted", FITTED_PARAMS], "planer")
case("evaluate target index 4", ["evaluate", "--task", "spatial", "--target-index", "4", "--params", "thesis"],
     "target index 4")
case("evaluate --trajectory under a regular file", [*PLANAR, "--trajectory", "regular/t.csv"], "regular/t.csv",
     outputs=["regular/t.csv"])
case("evaluate zero duration", [*PLANAR, "--duration", "0"], "duration")
case("evaluate dt 1e-300", [*PLANAR, "--dt", "1e-300"], "1e-300", budget=True)
case("simulate --out under a regular file", ["simulate", *SHORT, "--duration", "0.1", "--out", "regular/s.csv"],
     "regular/s.csv")
case("optimize evals 0", ["optimize", "--task", "planar", "--whip", "fitted", "--evals", "0", "--out", "opt"],
     "evaluations = 0", outputs=["opt"])
case("optimize evals not an integer",
     ["optimize", "--task", "planar", "--whip", "fitted", "--evals", "1e308", "--out", "opt"], "1e308",
     outputs=["opt"])
case("optimize unknown algorithm",
     ["optimize", "--task", "planar", "--whip", "fitted", "--algorithm", "magic", "--out", "opt"], "magic",
     outputs=["opt"])
case("optimize --out a regular file", ["optimize", "--task", "planar", "--whip", "fitted", "--out", "regular"],
     "regular")
case("landscape step 0", ["landscape", "--task", "planar", "--whip", "fitted", "--ranges", "thesis", "--step", "0",
                          "--out", "l.csv"], "step", outputs=["l.csv"])
case("landscape step 1e-300",
     ["landscape", "--task", "planar", "--whip", "fitted", "--ranges", "thesis", "--step", "1e-300", "--out",
      "l.csv"], "1e-300", outputs=["l.csv"], budget=True)
case("landscape step 1e-6 (too many grid points)",
     ["landscape", "--task", "planar", "--whip", "fitted", "--ranges", "thesis", "--step", "1e-6", "--out",
      "l.csv"], "grid points", outputs=["l.csv"], budget=True)
case("landscape nothing to vary", ["landscape", "--task", "planar", "--whip", "fitted"], "expected exactly one")
case("landscape threads 0", ["landscape", "--task", "planar", "--whip", "fitted", "--ranges", "thesis", "--threads",
                             "-1", "--out", "l.csv"], "-1", outputs=["l.csv"])
case("landscape damping list with a non-number", ["landscape", "--task", "planar", "--whip", "fitted", "--ranges", "thesis",
                                      "--dampings", "0.1,x", "--out", "l.csv"], "--dampings",
     outputs=["l.csv"])
case("energy unknown method", ["energy", "--method", "drop", "--node-counts", "2"], "drop")
case("energy node count 0", ["energy", "--method", "release", "--node-counts", "0"], "--node-counts")
case("energy node count list empty", ["energy", "--method", "release", "--node-counts", ""], "--node-counts")
case("energy duration 1e308", ["energy", "--method", "release", "--node-counts", "2", "--duration", "1e308"],
     "duration", budget=True)
case("integrators unknown integrator", ["integrators", "--integrators", "euler"], "euler")
case("integrators dts not a number", ["integrators", "--dts", "1e-3,abc"], "abc")
case("modes unknown source", ["modes", *SHORT, "--source", "guess"], "guess")
case("fit node-counts reversed", ["fit", "--frequency", "2", "--decay-time", "3", "--total-length", "1", "--total-mass", "0.1", "--node-counts", "5:2"], "5:2")
case("fit nodes 0", ["fit", "--frequency", "2", "--decay-time", "3", "--total-length", "1", "--total-mass", "0.1", "--nodes", "0"], "--nodes")
case("spectrum duration 1e308", ["spectrum", *SHORT, "--duration", "1e308"], "1e+308", budget=True)
case("decay-fit sample rate 1e308", ["decay-fit", *SHORT, "--sample-rate", "1e308"], "1e+308", budget=True)
case("export-mjcf --out under a regular file", ["export-mjcf", *SHORT, "--out", "regular/m.xml"], "regular/m.xml")
case("bench steps 0", ["bench", "--steps", "0"], "--steps")
case("results unknown option", ["results", "--checkk"], "--checkk")
case("sweep spec missing", ["sweep", "absent_spec.json", "--out", "sw"], "absent_spec.json", outputs=["sw"])
case("crosscheck unknown task", ["crosscheck", "--task", "planer"], "planer")
case("animate trajectory missing", ["animate", "absent.csv", "--out", "a.mp4"], "absent.csv", outputs=["a.mp4"])
case("compare-optimizers unknown whip", ["compare-optimizers", "--whips", "shrot", "--evals", "10"], "shrot")


# ---- issue 33: the size budget's gaps, a model file that is not a regular file, more threads than items ----
case("energy node counts 1:100000", ["energy", "--method", "release", "--node-counts", "1:100000", "--out", "en"],
     "the energy study's work over 100000 node counts", outputs=("en",), budget=True)
case("integrators dts 1e-12", ["integrators", *UNIFORM, "--duration", "1", "--dts", "1e-12", "--repeats", "1"],
     "steps (duration / dt) = 1 / 1e-12", budget=True)
case("evaluate 1e9 trajectory rows", [*PLANAR, "--duration", "1e5", "--trajectory", "t.csv", "--trajectory-rate", "1e4"],
     "trajectory rows (duration x rate)", outputs=("t.csv",), budget=True)
case("evaluate trajectory rate inf", [*PLANAR, "--trajectory", "t.csv", "--trajectory-rate", "inf"],
     "--trajectory-rate 'inf' is not a number", outputs=("t.csv",))
case("bench steps 1e12", ["bench", "--steps", "1000000000000"], "--steps 1000000000000", budget=True)
case("model file /dev/zero", ["info", "--model", "/dev/zero"], "not a regular file", budget=True)
case("model file a folder", ["info", "--model", "."], "is a folder")
case("model file neither JSON nor MJCF", ["info", "--model", "plain.txt"], "starts with 'nodes 3'")
case("MJCF option for a JSON file", ["info", "--model", "missing_mass.json", "--strict"], "--strict with the JSON model file")
case("model file unknown key", ["info", "--model", "misspelt.json"], 'unknown key "whip.stifness"')
case("model file unknown top-level key", ["info", "--model", "top_key.json"], 'unknown key "arms"')
case("model file duplicate key", ["info", "--model", "duplicate.json"], 'the key "mass" is given twice')
case("model file denormal mass", ["info", "--model", "denormal.json"], "node 1 mass = 1e-320")
case("mass 1e-320", ["info", *UNIFORM[:4], "--mass", "1e-320"], "--mass 1e-320")
case("length 1e-320", ["info", "--nodes", "3", "--length", "1e-320", "--mass", "0.1"], "--length 1e-320")
case("taper 1e308", ["info", "--whip", "short", "--taper", "1e308"], "--taper")
case("target 1e308", [*PLANAR, "--target", "1e308,0,0"], "--target 1e+308,0,0: expected finite coordinates within 1000 m")
case("t0 at the duration", [*PLANAR, "--t0", "3", "--duration", "3"], "--t0 3 with the duration 3")
case("out empty", ["simulate", *SHORT, "--duration", "0.1", "--out", ""], "--out: an empty value")
case("trajectory empty", [*PLANAR, "--trajectory="], "--trajectory: an empty value")
case("resume without out", ["optimize", "--task", "planar", "--whip", "fitted", "--evals", "3", "--resume"],
     "--resume without --out")
case("polish-evals without polish", ["optimize", "--task", "planar", "--whip", "fitted", "--evals", "3",
                                     "--polish-evals", "10"], "--polish-evals 10 without --polish")
# ---- issue 33, round 3: outputs that are not regular files, options with no effect, sizes that do not read back ----
case("simulate --out /dev/full", ["simulate", *SHORT, "--duration", "0.01", "--out", "/dev/full"],
     "'/dev/full' is a character device")
case("simulate --out a FIFO", ["simulate", *SHORT, "--duration", "0.01", "--out", "fifo"], "'fifo' is a FIFO")
case("evaluate --out a folder", [*PLANAR, "--duration", "0.3", "--out", "."], "is a folder")
case("landscape --out in a missing folder", ["landscape", "--task", "planar", "--whip", "short", "--duration", "0.3",
     "--around=-1.367,0.015,1.571,0.054,0.810", "--vary", "phi_1f,D", "--half-width", "0.01", "--out", "nodir/l.csv"],
     "its folder 'nodir' does not exist", outputs=["nodir"])
case("target-index on the planar task", [*PLANAR, "--target-index", "2"], "--target-index 2 with --task planar")
case("rtol without CVODE", [*PLANAR, "--rtol", "1e-9"], "--rtol with --integrator semi-implicit-euler")
case("start without amplitude", ["simulate", *SHORT, "--duration", "0.1", "--start", "0.5"],
     "--start without --amplitude")
case("landscape threshold nan", ["landscape", "--task", "planar", "--whip", "short", "--from", "regular",
     "--threshold", "nan"], "--threshold 'nan'")
case("landscape threshold without --from", ["landscape", "--task", "planar", "--whip", "short", "--ranges", "thesis",
     "--threshold", "0.1"], "--threshold without --from")
case("dampings empty", ["landscape", "--task", "planar", "--whip", "short", "--ranges", "thesis", "--dampings", ""],
     "--dampings: an empty value")
case("dampings repeated", ["modes", "--whip", "short", "--dampings", "0.001,0.001"], "--dampings repeats 0.001")
case("node counts repeated", ["energy", "--method", "release", "--node-counts", "1,1", "--duration", "0.1"],
     "--node-counts repeats 1")
case("rtols without a CVODE scheme", ["integrators", "--integrators", "rk4", "--rtols", "0"], "--rtols with")
case("version extra", ["--version", "extra"], "--version with 'extra'")
case("length subnormal", ["info", "--nodes", "3", "--length", "4.9e-324", "--mass", "0.1"], "--length 4.9e-324")
case("simulate angle 1e308", ["simulate", *SHORT, "--duration", "0.1", "--angle", "1e308"], "--angle 1e+308")
case("evaluate params 1e308", ["evaluate", "--task", "planar", "--whip", "fitted", "--params=1e308,0,0,0,0.8"],
     "phi_1i = 1e+308")
case("export-mjcf 97 nodes (not readable back)", ["export-mjcf", "--nodes", "97", "--length", "0.01", "--mass",
     "0.01", "--out", "m.xml"], "nests 97 bodies: expected at most 96", outputs=["m.xml"])
case("a 60,000-number list is cut", ["landscape", "--task", "planar", "--whip", "short",
     "--around=-1.367,0.015,1.571,0.054,0.810", "--vary", ",".join(["1"] * 60000)], "characters cut")
case("crosscheck task option without --task", ["crosscheck", "--whip", "short", "--movement", "two"],
     "--movement without --task")
case("fit frequency 1e308", ["fit", "--frequency", "1e308", "--decay-time", "2", "--total-length", "1",
     "--total-mass", "0.1", "--nodes", "3"], "--frequency 1e+308")
# Counts at their limit + 1.
case("nodes at the limit + 1", ["info", "--nodes", "100001", "--length", "0.01", "--mass", "0.01"],
     "--nodes 100001: expected an integer 1 <= N <= 100000")
case("node counts at the limit + 1", ["energy", "--method", "release", "--node-counts", "100001"],
     "--node-counts item 1 '100001'")
case("evals beyond an int", ["optimize", "--task", "planar", "--whip", "short", "--evals", "100000000000"],
     "--evals 100000000000: expected an integer")
case("pad-to beyond an int", ["spectrum", "--whip", "short", "--pad-to", "100000000000"], "--pad-to '100000000000'")


def run_case(root, name, args, code, text, outputs, budget):
    folder = tempfile.mkdtemp(dir=root)
    for file_name, data in MODEL_FILES.items():
        with open(os.path.join(folder, file_name), "wb") as f:
            f.write(data)
    open(os.path.join(folder, "regular"), "w").close()
    os.mkfifo(os.path.join(folder, "fifo"))
    start = time.monotonic()
    try:
        p = subprocess.run([WHIP, *args], cwd=folder, capture_output=True, timeout=60)
    except subprocess.TimeoutExpired:
        return [f"{name}: no answer in 60 s"], 60.0
    elapsed = time.monotonic() - start
    problems = []
    lines = p.stderr.decode(errors="replace").splitlines()
    if p.returncode != code:
        problems.append(f"exit {p.returncode}, expected {code}")
    if len(lines) != 1 or not lines[0].startswith("whip: error:"):
        problems.append(f"expected one 'whip: error:' line, got {len(lines)}: {lines[:3]}")
    elif len(lines[0]) > 300:
        problems.append(f"an error line of {len(lines[0])} characters: expected at most 300")
    elif text not in lines[0]:
        problems.append(f"the error line does not name '{text}': {lines[0]}")
    for out in outputs:
        if os.path.lexists(os.path.join(folder, out)):
            problems.append(f"output '{out}' left behind")
    shutil.rmtree(folder)
    shown = " ".join(a if len(a) < 80 else a[:40] + "..." for a in args)
    return [f"{name} (whip {shown}): {p}" for p in problems], elapsed


def main():
    root = tempfile.mkdtemp(prefix="whip_bad_input_")
    failures = []
    try:
        for name, args, code, text, outputs, budget in CASES:
            problems, elapsed = run_case(root, name, args, code, text, outputs, budget)
            failures += problems
            if budget:
                print(f"budget case '{name}': exit {code} in {elapsed:.3f} s")
    finally:
        shutil.rmtree(root, ignore_errors=True)
    for f in failures:
        print("FAIL:", f)
    print(f"{len(CASES)} bad-input cases, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
