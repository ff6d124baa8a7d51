#!/usr/bin/python3
"""Docs that run as written (issue 22): every command of README.md and docs/*.md, run, then
`git status --porcelain` must be what it was (the examples write to out/, git-ignored).

Takes about 3.5 minutes on the 2-core development machine at load 4-5 (not part of ctest or .ci/run).

Every line of a ```sh block is a command (a trailing backslash continues it; a `for ... done`
loop is one command). Each runs with bash in a fresh copy of the repository root (a temporary
folder of symbolic links to every top-level entry but out/), so anything written into the source
tree shows in `git status`. Each document is a guide of its own: it starts with an empty out/,
and its commands run in its order, so a plot finds the CSV the command above it wrote; a shell
variable set by one command (P=$(...)) is set for the ones after it. build/ is on PATH (so
`whip` is build/whip); mpirun may run as root here (OMPI_ALLOW_RUN_AS_ROOT). Commands that run for minutes are cut short by documented options (CUTS: the
--evals, --duration, --step, ... of the command's own --help), and the cut is printed.
Commands that cannot run here are skipped with the reason (SKIP).

Usage: scripts/check-docs-commands.py [--build DIR] [--only FILE,...] [--list]
Exit 0 when every command that ran passed and the tree is as clean as before; 1 otherwise.
"""
import argparse
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (pattern, reason): commands not run here.
SKIP = [
    (r"^git clone", "clones the repository"),
    (r"run-default\.sh", "installs packages (sudo) and runs the 600-evaluation main job; its steps run below"),
    (r"scripts/test\.sh|^ctest |^cmake ", "builds and tests the project (ctest does that)"),
    (r"^sudo ", "installs packages"),
    (r"^srun ", "needs a Slurm cluster"),
    (r"venv --system-site-packages|whip-venv/bin/", "the pip install in a venv and its use (minutes; ctest "
     "python_pip_install runs it: tests/python/pip_install.sh)"),
    (r"whip_bench ", "the kernel benchmark (minutes; docs/performance.md)"),
    (r"whip_tests ", "the Catch2 suite (ctest runs it)"),
    (r"scripts/results-(runs|polish)\.sh|scripts/results-collect\.py", "issue 16's result runs (hours)"),
    (r"scripts/compare-global\.sh", "issue 36's comparison: 112 optimisations (an hour and more; docs/performance.md)"),
    (r"scripts/main-job-timing\.sh", "times the main job against DIRECT-L 600 (minutes; runs run-default.sh)"),
    (r"--markdown docs/", "rewrites docs/results.md by design"),
    (r"scripts/results-equal-budget\.py +#", "needs scripts/results-runs.sh's runs (hours; skipped above)"),
    (r"--params LIST|--params=…|NAME FAMILY", "a synopsis with placeholders"),
    (r"for t in 1 2 3; do WHIP_TARGET", "three 600-evaluation spatial runs (the single-target line runs, cut)"),
    (r"--node-joint direction --out out/dir_t1", "600 spatial evaluations with direction nodes (docs/spatial-task.md)"),
    (r"classify-failures\.py out/dir_t1", "needs the 600-evaluation direction-node run (skipped above)"),
    # docs/studies.md: the studies' sweeps run for many minutes each (their compute is tabled there):
    # their loops are cut to one point per spec (--limit, below); the plots need the whole tables
    (r"for s in taper_", "the taper study's 28 optimisations: even one point per spec is four optimisations of 300 "
     "to 600 evaluations, over the 240 s limit (compute in docs/studies.md; ctest cli_taper runs a small one)"),
    (r"for s in impedance_", "the impedance study's 52 optimisations: even one point per spec is four optimisations "
     "of 700 evaluations (about 210 s of CPU), too near the 240 s limit (compute in docs/studies.md)"),
    (r"plot_motor_noise\.py out/studies", "needs the ten motor-noise sweeps' whole tables (cut above)"),
    (r"plot_impedance\.py out/studies", "needs the impedance sweeps' whole tables (skipped above)"),
    (r"(check-tip-speed|plot_taper)\.py out/studies", "needs the taper sweeps' whole tables (cut above; ctest cli_taper "
     "runs the check on a small sweep)"),
]
# (pattern, (regex, replacement), ...): how a long command is cut short, by its own options.
CUTS = [
    (r"\boptimize\b", (r"--evals \d+", "--evals 12"), (r"--polish-evals \d+", "--polish-evals 6")),
    (r"\bcompare-optimizers\b", (r"--evals \d+", "--evals 6"), (r"--seeds \d+", "--seeds 1"),
     (r"$", " --duration 1 --threads 2")),
    (r"WHIP_EVALS=\d+", (r"WHIP_EVALS=\d+", "WHIP_EVALS=8")),
    (r"\benergy\b", (r" --duration \d+", ""), (r"(--method \S+)", r"\1 --duration 2")),
    (r"\bintegrators\b(?!\S)", (r"(build/)?whip integrators", r"\g<0> --duration 0.3 --dts 1e-3,1e-4 --rtols 1e-6,1e-8 "
                                                             r"--reference-dt 1e-4 --repeats 1")),
    (r"\blandscape\b", (r"--step [0-9.]+", ""), (r"(--out \S+)", r"--step 0.4 --duration 1 --threads 2 \1")),
    (r"\blandscape\b.*--from", (r"--from", "--threshold 2 --from")),  # the cut optimisation has no L < 0.05
    (r"whip sweep data/sweeps/\$s\.json", (r"--threads 1", "--threads 1 --limit 1")),  # the studies' loops: one point per spec
    (r"plot_convergence\.py.*--parameters", (r"--threshold 0\.05", "--threshold 2")),  # nor here
    (r"\blandscape\b.*--around", (r"--step 0\.4", "--step 0.05")),  # a slice +-0.1 wide: 5 x 5 points
    (r"\bspectrum\b", (r"(--damping \S+)", r"\1 --duration 12 --segment-start 2 --segment-end 12")),
    (r"\bdecay-fit\b", (r"decay-fit", "decay-fit --duration 12")),
    (r"\bcrosscheck --suite", (r"--suite", "--suite --no-timing")),  # its speed-up verdict is a timing: load-dependent
    (r"\bcrosscheck\b(?!.*--suite)", (r"--duration \d+", "--duration 2"), (r"$", " --states 10 --no-timing")),
    (r"\bbench\b", (r"bench", "bench --repeats 3 --steps 200 --aba-calls 500 --node-counts 5,25")),
    (r"\bwrist --locked", (r"(--whip \S+)", r"\1 --duration 1.5")),
]


def commands_of(path):
    """[(line, text)] of the ```sh blocks of a Markdown file."""
    out, block, pending, start, depth = [], False, "", 0, 0
    for n, line in enumerate(open(path, encoding="utf-8"), 1):
        stripped = line.rstrip("\n")
        if stripped.lstrip().startswith("```"):
            block = not block and stripped.lstrip()[3:].strip() == "sh"
            continue
        if not block:
            continue
        body = stripped.strip()
        if not pending and (not body or body.startswith("#")):
            continue
        if not pending:
            start = n
        pending += ("\n" if pending else "") + stripped
        if re.match(r"^(for|while)\b", body):
            depth += 1
        if re.search(r"\bdone\b", body) and not body.startswith("#"):
            depth -= body.count("done")
        if body.endswith("\\") or depth > 0:
            continue
        out.append((start, pending))
        pending, depth = "", 0
    return out


def skip_reason(text):
    for pattern, reason in SKIP:
        if re.search(pattern, text):
            return reason
    return None


def cut(text):
    """The command with the cuts of every matching rule applied, and whether one applied."""
    applied = False
    for rule in CUTS:
        pattern, subs = rule[0], rule[1:]
        if not re.search(pattern, text):
            continue
        lines = text.split("\n")
        for i, line in enumerate(lines):
            if re.search(pattern, line) and not line.strip().startswith("#"):
                code, sep, comment = line.partition("  #")
                for regex, replacement in subs:
                    code = re.sub(regex, replacement, code.rstrip(), count=1)
                lines[i] = code + (sep + comment if sep else "")
                applied = applied or bool(subs)
        text = "\n".join(lines)
    return text, applied


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--build", default="build", help="the build folder holding whip (default build)")
    p.add_argument("--only", help="comma-separated documents (e.g. README.md,docs/wrist.md)")
    p.add_argument("--list", action="store_true", help="print the commands as they would run; run nothing")
    p.add_argument("--timeout", type=int, default=240, help="seconds per command (default 240)")
    p.add_argument("--keep", action="store_true", help="keep the temporary root (its out/ holds what the commands wrote)")
    a = p.parse_args()
    os.chdir(ROOT)
    docs = ["README.md"] + sorted(glob.glob("docs/*.md"))
    if a.only:
        docs = [d for d in docs if d in a.only.split(",")]
    env = dict(os.environ, PATH=os.path.abspath(a.build) + os.pathsep + os.environ["PATH"],
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    before = subprocess.run(["git", "status", "--porcelain"], capture_output=True, text=True).stdout
    root = tempfile.mkdtemp(prefix="whip-docs-")
    for entry in os.listdir(ROOT):
        if entry != "out":
            os.symlink(os.path.join(ROOT, entry), os.path.join(root, entry))

    ran = passed = skipped = 0
    failures = []
    t0 = time.time()
    for doc in docs:
        shutil.rmtree(os.path.join(root, "out"), ignore_errors=True)
        os.mkdir(os.path.join(root, "out"))
        assignments = []  # P=$(...) lines of this document, for the commands after them
        for line, text in commands_of(doc):
            where = f"{doc}:{line}"
            reason = skip_reason(text)
            if reason:
                skipped += 1
                print(f"SKIP {where}: {reason}")
                continue
            command, was_cut = cut(re.sub(r"\\\n\s*", " ", text))  # continuation lines joined
            script = "\n".join(assignments + [command])
            if re.fullmatch(r"[A-Za-z_]\w*=(\$\(.*\)|[^\s;]+)", command, re.S):  # a variable, not VAR=x command
                assignments.append(command)
            if a.list:
                print(f"RUN  {where}{' (cut)' if was_cut else ''}: {command}")
                continue
            ran += 1
            start = time.time()
            try:
                r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", script], cwd=root, env=env, capture_output=True,
                                   text=True, timeout=a.timeout)
                rc, err = r.returncode, r.stderr.strip().splitlines()[-1:] if r.stderr.strip() else []
            except subprocess.TimeoutExpired:
                rc, err = "timeout", [f"over {a.timeout} s"]
            # A documented failure (the explicit-damping ablation exits 3, as its text says) passes.
            ok = rc == 0 or (rc == 3 and "--explicit-damping" in command)
            wall = time.time() - start
            status = "ok  " if ok else "FAIL"
            print(f"{status} {where} ({wall:.1f} s{', cut' if was_cut else ''}): {command.splitlines()[0][:110]}")
            if ok:
                passed += 1
            else:
                entry = f"{where}: exit {rc}: {' '.join(err)[:300]}"
                failures.append(entry)
                print("     ", entry)
    if a.keep:
        print(f"kept {root}")
    else:
        shutil.rmtree(root)
    if a.list:
        return 0
    after = subprocess.run(["git", "status", "--porcelain"], capture_output=True, text=True).stdout
    print(f"\n{ran} commands ran, {passed} passed, {len(failures)} failed, {skipped} skipped; "
          f"{time.time() - t0:.0f} s")
    clean = before == after
    if not clean:
        print("git status changed: the commands wrote into the source tree:")
        print("\n".join(sorted(set(after.splitlines()) - set(before.splitlines()))))
    else:
        print("git status --porcelain: unchanged" + (" (clean)" if not after else " (as before the run)"))
    for f in failures:
        print("FAILED:", f)
    return 0 if clean and not failures else 1


if __name__ == "__main__":
    sys.exit(main())
