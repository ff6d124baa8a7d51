#!/usr/bin/python3
"""The layout rules of issue 12, checked on the source tree (ctest layout_rules).

1. Every file in apps/cli/ stays under 150 lines, and no function there is over 60 lines
   (a function: a line at column 0 that opens a brace, up to its closing brace at column 0).
2. No library message names a command-line flag: no string literal in core/, dynamics/,
   integrators/, control/, optimize/ or apps/studies/ holds "--" followed by a letter.
3. Dependencies point one way: no file in a layer includes a higher layer. Every folder of
   sources is a layer (apps/* included) or named in NOT_LAYERS; project headers are included in
   one style ("core/model.hpp"); cmake/WhipLayers.cmake draws the same arrows for the engine.

Usage: check_layout.py SOURCE_DIR   (exit 1 with one line per violation)
       check_layout.py --self-test  (a small tree with known violations must give exactly those)
"""
import os
import re
import sys

# Every folder of sources is one layer (a layer's subfolders, core/io and
# optimize/signal, belong to it). What each layer may include besides itself:
# integrators and control do not know each other; cmake/WhipLayers.cmake builds
# the same arrows as include folders, so a wrong include also fails to compile.
ENGINE = ["core", "dynamics", "integrators", "control", "optimize"]
ALLOWED = {
    "core": [],
    "dynamics": ["core"],
    "integrators": ["core", "dynamics"],
    "control": ["core", "dynamics"],
    "optimize": ["core", "dynamics", "integrators", "control"],
    "apps/studies": ENGINE,
    "apps/bench": ENGINE + ["apps/studies"],  # the step-ratio probe times the studies' engine harness
    "apps/mujoco": ENGINE + ["apps/studies"],
    "apps/mpi": ENGINE + ["apps/studies"],
    "apps/python": ENGINE + ["apps/studies"],
    "apps/cli": ENGINE + ["apps/studies", "apps/mujoco", "apps/mpi"],
}
LAYERS = list(ALLOWED)
# The front ends, whose messages and docstrings may name command-line flags.
FRONT_ENDS = ["apps/cli", "apps/mpi", "apps/bench", "apps/python"]
# Folders with sources that are no layer: the tests, the examples (user code, in the installed <whip/...> form),
# the plot scripts.
NOT_LAYERS = ["tests", "examples", "apps/plots", "scripts", "cmake", "docs", "data"]
FLAG_IN_STRING = re.compile(r'"[^"]*--[a-z]')
INCLUDE = re.compile(r'#include "([^"]+)"')
ANGLE_PROJECT_INCLUDE = re.compile(r'#include <((?:whip/)?(?:core|dynamics|integrators|control|optimize|apps|studies)/[^>]+)>')
CMAKE_FOLDERS = re.compile(r"set\(WHIP_FOLDERS_(\w+) ([^)]*)\)")


def sources(root, folder, recursive=True):
    d = os.path.join(root, folder)
    out = []
    for here, dirs, files in os.walk(d):
        out += [os.path.join(here, f) for f in files if f.endswith((".cpp", ".hpp"))]
        if not recursive:
            break
    return sorted(out)


def unplaced_sources(root):
    """Source files in a folder that is neither a layer nor one of NOT_LAYERS."""
    out = []
    for here, dirs, files in os.walk(root):
        rel = os.path.relpath(here, root)
        dirs[:] = [d for d in dirs if not d.startswith((".", "build", "out"))]
        if rel == "." or any(rel == x or rel.startswith(x + "/") for x in LAYERS + NOT_LAYERS):
            continue
        out += [os.path.join(rel, f) for f in files if f.endswith((".cpp", ".hpp"))]
    return sorted(out)


def cmake_arrows(root):
    """The include folders of cmake/WhipLayers.cmake, per engine layer, expanded."""
    path = os.path.join(root, "cmake", "WhipLayers.cmake")
    if not os.path.exists(path):
        return None
    folders = {}
    with open(path) as f:
        for name, items in CMAKE_FOLDERS.findall(f.read()):
            out = []
            for item in items.split():
                m = re.fullmatch(r"\$\{WHIP_FOLDERS_(\w+)\}", item)
                out += folders.get(m.group(1), []) if m else [item]
            folders[name] = out
    return folders


def long_functions(path, limit):
    out = []
    start = None
    with open(path) as f:
        lines = f.read().split("\n")
    for n, line in enumerate(lines, 1):
        if start is None:
            if line and not line[0].isspace() and line.rstrip().endswith("{") and not line.startswith(
                    ("namespace", "struct", "class", "enum", "extern", "#", "//")) and "=" not in line.split("(")[0]:
                start = n
        elif line.startswith("}"):
            if n - start + 1 > limit:
                out.append((start, n - start + 1, lines[start - 1].strip()))
            start = None
    return out


def layer_of(include):
    for layer in sorted(LAYERS + ["tests"], key=len, reverse=True):
        if include.startswith(layer + "/"):
            return layer
    return None


def self_test():
    import tempfile
    with tempfile.TemporaryDirectory() as root:
        for layer in LAYERS:
            os.makedirs(os.path.join(root, layer))
        body = "\n".join(["  x();"] * 61)
        with open(os.path.join(root, "apps/cli/cmd_long.cpp"), "w") as f:
            f.write(f"void f() {{\n{body}\n}}\n")
        with open(os.path.join(root, "optimize/bad.cpp"), "w") as f:
            f.write('#include "apps/studies/task_study.hpp"\nconst char* m = "use --evals N";\n')
        with open(os.path.join(root, "apps/python/bad.cpp"), "w") as f:
            f.write('#include "apps/cli/options.hpp"\n#include <whip/core/model.hpp>\n')
        os.makedirs(os.path.join(root, "stray"))
        with open(os.path.join(root, "stray/lost.cpp"), "w") as f:
            f.write("int x;\n")
        bad = check(root)
    expected = 6
    print(f"self-test: {len(bad)} violation(s) found, expected {expected}")
    for line in bad:
        print("  " + line)
    return 0 if len(bad) == expected else 1


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    bad = check(root)
    for line in bad:
        print(line)
    print(f"{len(bad)} layout violation(s)" if bad else "layout rules hold")
    return 1 if bad else 0


def check(root):
    bad = []
    for path in sources(root, "apps/cli", recursive=False):
        rel = os.path.relpath(path, root)
        with open(path) as f:
            n = f.read().count("\n")
        if n >= 150:
            bad.append(f"{rel}: {n} lines, expected under 150")
        for start, length, sig in long_functions(path, 60):
            bad.append(f"{rel}:{start}: function of {length} lines, expected at most 60: {sig}")
    for layer in LAYERS:
        for path in sources(root, layer):
            rel = os.path.relpath(path, root)
            with open(path) as f:
                text = f.read()
            if layer not in FRONT_ENDS:
                for n, line in enumerate(text.split("\n"), 1):
                    code = line.split("//")[0]
                    if FLAG_IN_STRING.search(code):
                        bad.append(f"{rel}:{n}: a library message names a command-line flag: {line.strip()}")
            for inc in INCLUDE.findall(text):
                other = layer_of(inc)
                if other and other != layer and other not in ALLOWED[layer]:
                    bad.append(f"{rel}: includes {inc}: {layer} may not depend on {other}")
            for inc in ANGLE_PROJECT_INCLUDE.findall(text):
                bad.append(f"{rel}: includes <{inc}>: expected the project's one include style, \"{inc.replace('whip/', '', 1)}\"")
    for rel in unplaced_sources(root):
        bad.append(f"{rel}: a source file outside every layer (tests/layout/check_layout.py LAYERS)")
    arrows = cmake_arrows(root)
    for layer in ENGINE if arrows is not None else []:
        built = sorted(set(arrows.get(layer, [])) - {layer})
        if built != sorted(ALLOWED[layer]):
            bad.append(f"cmake/WhipLayers.cmake: WHIP_FOLDERS_{layer} gives {built}, expected {sorted(ALLOWED[layer])}")
    return bad


if __name__ == "__main__":
    sys.exit(main())
