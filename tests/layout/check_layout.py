#!/usr/bin/python3
"""The layout rules of issue 12, checked on the source tree (ctest layout_rules).

1. Every file in apps/cli/ stays under 150 lines, and no function there is over 60 lines
   (a function: a line at column 0 that opens a brace, up to its closing brace at column 0).
2. No library message names a command-line flag: no string literal in core/, dynamics/,
   integrators/, control/, optimize/ or apps/studies/ holds "--" followed by a letter.
3. Dependencies point one way: no file in a layer includes a higher layer.

Usage: check_layout.py SOURCE_DIR   (exit 1 with one line per violation)
       check_layout.py --self-test  (a small tree with one violation of each rule must give three)
"""
import os
import re
import sys

LAYERS = ["core", "dynamics", "integrators", "control", "optimize", "apps/studies", "apps/mujoco", "apps/cli"]
# What each layer may include (besides itself): integrators and control do not know each other.
ALLOWED = {
    "core": [],
    "dynamics": ["core"],
    "integrators": ["core", "dynamics"],
    "control": ["core", "dynamics"],
    "optimize": ["core", "dynamics", "integrators", "control"],
    "apps/studies": ["core", "dynamics", "integrators", "control", "optimize"],
    "apps/mujoco": ["core", "dynamics", "integrators", "control", "optimize", "apps/studies"],
    "apps/cli": ["core", "dynamics", "integrators", "control", "optimize", "apps/studies", "apps/mujoco"],
}
FLAG_IN_STRING = re.compile(r'"[^"]*--[a-z]')
INCLUDE = re.compile(r'#include "([^"]+)"')


def sources(root, folder):
    d = os.path.join(root, folder)
    return sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith((".cpp", ".hpp")))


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
    for layer in sorted(LAYERS + ["apps/mujoco", "apps/bench", "tests"], key=len, reverse=True):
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
        bad = check(root)
    expected = 3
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
    for path in sources(root, "apps/cli"):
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
            if layer != "apps/cli":
                for n, line in enumerate(text.split("\n"), 1):
                    code = line.split("//")[0]
                    if FLAG_IN_STRING.search(code):
                        bad.append(f"{rel}:{n}: a library message names a command-line flag: {line.strip()}")
            for inc in INCLUDE.findall(text):
                other = layer_of(inc)
                if other and other != layer and other not in ALLOWED[layer]:
                    bad.append(f"{rel}: includes {inc}: {layer} may not depend on {other}")
    return bad


if __name__ == "__main__":
    sys.exit(main())
