"""The probe's table (tests/cli_option_probe.py): a cheap base invocation per command, the
files each case's folder holds, and the bad values that are in fact meaningful for an option."""
import os
import subprocess

PARAMS = "--params=-1.367,0.015,1.571,0.054,0.810"
PLANAR = ["--task", "planar", "--whip", "short", "--duration", "0.3"]

# A cheap invocation of each command that succeeds (exit 0) in the case's folder.
BASES = {
    "info": ["info", "--whip", "short"],
    "forward": ["forward", "--whip", "short", "--q", "0.1,0.2,0,0,0,0,0,0,0,0", "--qd", "0,0,0,0,0,0,0,0,0,0"],
    "evaluate": ["evaluate", *PLANAR, PARAMS, "--out", "t.csv"],
    "optimize": ["optimize", *PLANAR, "--evals", "3", "--out", "o"],
    "simulate": ["simulate", "--whip", "short", "--duration", "0.02", "--out", "s.csv"],
    "energy": ["energy", "--method", "release", "--node-counts", "2", "--duration", "0.02", "--out", "e"],
    "integrators": ["integrators", "--nodes", "2", "--length", "0.1", "--mass", "0.1", "--duration", "0.02",
                    "--integrators", "rk4", "--dts", "1e-3", "--reference-dt", "1e-4", "--repeats", "1",
                    "--out", "i.csv"],
    "landscape": ["landscape", *PLANAR, "--around", "-1.367,0.015,1.571,0.054,0.810", "--vary", "phi_1f,D",
                  "--half-width", "0.01", "--step", "0.01", "--threads", "1", "--out", "l.csv"],
    "compare-optimizers": ["compare-optimizers", "--task", "planar", "--duration", "0.3", "--whips", "short", "--algorithms", "direct-l",
                           "--evals", "3", "--seeds", "1", "--threads", "1", "--out", "c"],
    "modes": ["modes", "--whip", "short"],
    "fit": ["fit", "--frequency", "1.5", "--decay-time", "2", "--total-length", "1", "--total-mass", "0.1", "--nodes", "3"],
    "spectrum": ["spectrum", "--whip", "short", "--duration", "0.5", "--sample-rate", "200", "--segment-start", "0.1", "--segment-end", "0.4", "--pad-to", "1024", "--start", "0.05", "--width", "0.05"],
    "decay-fit": ["decay-fit", "--duration", "0.5"],
    "export-mjcf": ["export-mjcf", "--whip", "short", "--out", "m.xml"],
    "crosscheck": ["crosscheck", "--whip", "short", "--states", "2", "--repeats", "1",
                   "--timing-steps", "10"],
    "wrist": ["wrist", *PLANAR, "--arm", "planar-wrist", "--params=-1.367,0.015,0,1.571,0.054,0,0.810"],
    "bench": ["bench", "--repeats", "1", "--steps", "100", "--aba-calls", "100", "--node-counts", "2"],
    "animate": ["animate", "traj.csv", "--out", "a.gif", "--fps", "5"],
    "sweep": ["sweep", "spec.json", "--out", "w", "--threads", "1"],
    "sensitivity": ["sensitivity", *PLANAR, PARAMS, "--vary", "D", "--max-steps", "2", "--threads", "1",
                    "--out", "n", "--no-plot"],
}

SPEC = """{"task": {"task": "planar", "whip": "short", "duration": 0.3}, "point": "evaluate",
 "base": [-1.367, 0.015, 1.571, 0.054, 0.810], "seed": 1, "sample": {"kind": "grid"},
 "parameters": [{"name": "D", "from": 0.8, "to": 0.81, "count": 2}]}
"""


def setup_folder(folder, whip):
    """The files a case may name: a FIFO, a sweep spec and a short trajectory CSV."""
    os.mkfifo(os.path.join(folder, "fifo"))
    with open(os.path.join(folder, "spec.json"), "w") as spec:
        spec.write(SPEC)
    trajectory = os.path.join(folder, "traj.csv")
    if not os.path.exists(TRAJECTORY_CACHE):
        subprocess.run([whip, "evaluate", *PLANAR, PARAMS, "--trajectory", TRAJECTORY_CACHE, "--quiet"], check=True,
                       capture_output=True)
    os.symlink(TRAJECTORY_CACHE, trajectory)


TRAJECTORY_CACHE = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"whip-probe-traj-{os.getpid()}.csv")

# (command or "*", flag, value) that are meaningful, so exit 0 is right.
ACCEPTS = set()
for flag in ["--angle", "--amplitude", "--t0", "--start", "--tip-offset"]:
    ACCEPTS.add(("*", flag, "-1"))
for command in ["crosscheck"]:
    ACCEPTS.add((command, "--angle", "-1"))
# An output folder is created with its parents; "." is the current folder.
for command in ["optimize", "energy", "compare-optimizers", "sweep", "sensitivity"]:
    for value in ["nodir/x", "."]:
        ACCEPTS.add((command, "--out", value))
# An energy tolerance so large that the check never fires is the check off, as 0 is.
ACCEPTS.add(("*", "--energy-tolerance", "1e308"))
# Thresholds and limits where "no limit" is meaningful.
for flag in ["--max-cond", "--tolerance", "--tip-tolerance"]:
    ACCEPTS.add(("*", flag, "1e308"))
ACCEPTS.add(("results", "--tolerance", "1e308"))

# Errors whose line names the setting in words rather than by its flag (checked by eye, listed here).
NAMED_BY_CONTEXT = set()

# Meaningful values whose run diverges, reported as a numerical failure (exit 3): a 1 m pivot pulse in 0.05 s.
DIVERGES = {("spectrum", "--amplitude", "-1")}

# Meaningful values that make a long run (the probe's 30 s): a half-width clipped to the whole bounds.
LONG_RUNS = {("landscape", "--half-width", "1e308")}
