"""The `whip` console command of a pip install: runs the C++ CLI built with the
module (the build option WHIP_PIP_CLI), which lies in whip/cli/bin with its
plot scripts in whip/cli/share/whip/plots."""
import os
import sys


def executable():
    """The path of the bundled `whip` executable, or None when the install has none."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cli", "bin", "whip")
    return path if os.access(path, os.X_OK) else None


def main():
    exe = executable()
    if exe is None:
        sys.exit("whip: this install has no command-line program (it was built with WHIP_PIP_CLI=OFF); "
                 "the Python module works without it")
    os.execv(exe, [exe, *sys.argv[1:]])


if __name__ == "__main__":
    main()
