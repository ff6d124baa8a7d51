#!/bin/sh
# `pip install --no-build-isolation .` in a fresh venv (python3 -m venv
# --system-site-packages: Debian's numpy), then, from another folder, the
# installed package evaluates the fitted thesis optimum (L* = 0.015216 m) and
# the console command `whip --version` runs (ctest python_pip_install, label slow).
#   pip_install.sh SOURCE_DIR [PYTHON]   (PYTHON default /usr/bin/python3)
# The build reuses SOURCE_DIR/build-pip (WHIP_PIP_BUILD_DIR) and ccache.
set -eu
source=$1 python=${2:-/usr/bin/python3}
unset PYTHONPATH  # the venv's whip, not a build tree's
tmp=$(mktemp -d "${TMPDIR:-/tmp}/whip-pip.XXXXXX")
trap 'rm -rf "$tmp"' EXIT

"$python" -m venv --system-site-packages "$tmp/venv"
start=$(date +%s)
(cd "$source" && "$tmp/venv/bin/python" -m pip install --no-build-isolation --no-index . > "$tmp/pip.log" 2>&1) || {
  tail -n 40 "$tmp/pip.log"; exit 1; }
echo "pip_install: pip install took $(( $(date +%s) - start )) s"
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
"$tmp/venv/bin/python" -c "
import whip
assert whip.__file__.startswith('$tmp/venv/'), whip.__file__
e = whip.Task('planar').evaluate(whip.thesis_optimum('planar', 'fitted')['params'])
print('pip_install: whip', whip.__version__, 'from', whip.__file__)
print(f'pip_install: L* = {e.L_star:.6f} m')
assert f'{e.L_star:.6f}' == '0.015216', e
"
"$tmp/venv/bin/whip" --version
# The console command is the CLI, and it finds its data: the same optimum from it.
"$tmp/venv/bin/whip" evaluate --task planar --params=-1.367,0.015,1.571,0.054,0.810 | grep "^L\*  = 0.015216 m"
"$tmp/venv/bin/python" -m whip --version > /dev/null
echo "pip_install: ok"
