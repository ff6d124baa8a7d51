#!/bin/sh
# Installs the build tree to a temporary prefix, then configures, builds and
# runs examples/ against it with find_package(whip CONFIG REQUIRED), and checks
# that the installed whip executable, its plot scripts, the Python module, the
# man page (man whip) and the bash completion (whip <TAB>) are where the package
# says and work (ctest install_example).
#   install_example.sh CMAKE BUILD_DIR SOURCE_DIR PYTHON PYTHON_INSTALL_DIR [LDFLAGS]
# (PYTHON '-': no module to check; LDFLAGS: the example's link flags, e.g. the sanitizers')
set -eu
cmake=$1 build=$2 source=$3 python=$4 pydir=$5 ldflags=${6:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/whip-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
for f in include/whip/dynamics/aba.hpp include/whip/studies/task_study.hpp lib/cmake/whip/whipConfig.cmake \
         lib/cmake/whip/whipConfigVersion.cmake bin/whip share/whip/plots/plot_energy.py \
         share/whip/data/presets/fitted.json share/doc/whip/LICENSE share/doc/whip/README.md share/doc/whip/CHANGELOG.md \
         share/doc/whip/docs/python.md share/doc/whip/examples/whip_example.cpp \
         share/doc/whip/examples/notebooks/whip_task.ipynb share/whip/plots/viewer.html share/whip/plots/viewer.js \
         share/man/man1/whip.1 share/bash-completion/completions/whip; do
  test -e "$prefix/$f" || { echo "install_example: $prefix/$f is missing"; exit 1; }
done
# Nothing of the build machine leaks into the exported targets.
if grep -n -- "-march=native\|$source" "$prefix"/lib/cmake/whip/whipTargets*.cmake; then
  echo "install_example: the exported targets name a build-machine flag or the source tree"; exit 1
fi

# The installed copy of examples/ (P/share/doc/whip/examples), as a user finds it.
"$cmake" -S "$prefix/share/doc/whip/examples" -B "$tmp/example" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_EXE_LINKER_FLAGS="$ldflags" \
  > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log"; exit 1; }
"$cmake" --build "$tmp/example" > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; exit 1; }
out=$("$tmp/example/whip_example")
echo "$out"
echo "$out" | grep -q "^27 DOF" || { echo "install_example: expected 27 DOF"; exit 1; }
echo "$out" | grep -q "^L\* = 0.015216 m" || { echo "install_example: expected L* = 0.015216 m"; exit 1; }

# The installed executable finds its plot scripts under P/share/whip, not in the source tree.
"$prefix/bin/whip" --version
cd "$tmp"
"$prefix/bin/whip" modes --whip short --plot "$tmp/plots" > /dev/null
test -s "$tmp/plots/modes.png" || { echo "install_example: whip modes --plot drew nothing"; exit 1; }

# man whip: the installed page (help2man) names the commands and their options.
MANPATH="$prefix/share/man" man whip 2>/dev/null > "$tmp/man.txt" || { echo "install_example: man whip failed"; exit 1; }
for w in "whip optimize" "--evals" "whip animate" "FILE.html"; do
  grep -q -- "$w" "$tmp/man.txt" || { echo "install_example: man whip does not mention '$w'"; exit 1; }
done
# whip <TAB>: the installed bash completion completes commands and a command's options.
complete_words() {  # WORD... : what <TAB> after them offers, one line
  PATH="$prefix/bin:$PATH" bash -c '. "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _whip; echo "${COMPREPLY[*]}"' \
    - "$prefix/share/bash-completion/completions/whip" "$@"
}
[ "$(complete_words whip optim)" = "optimize" ] || { echo "install_example: whip optim<TAB>: '$(complete_words whip optim)'"; exit 1; }
[ "$(complete_words whip optimize --ev)" = "--evals" ] ||
  { echo "install_example: whip optimize --ev<TAB>: '$(complete_words whip optimize --ev)'"; exit 1; }
complete_words whip an | grep -qx animate || { echo "install_example: whip an<TAB>: '$(complete_words whip an)'"; exit 1; }

# The installed Python module.
[ "$python" = "-" ] || PYTHONPATH="$prefix/$pydir" "$python" -c "import whip, sys; assert whip.__file__.startswith('$prefix'), whip.__file__; print('python:', whip.__file__)"
echo "install_example: ok"
