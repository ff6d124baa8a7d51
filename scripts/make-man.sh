#!/bin/sh
# whip(1): the man page, made by help2man from the binary's own --help and --version, with a
# COMMANDS section holding every command's --help. Run by the build after whip is linked
# (CMakeLists.txt), installed by cmake --install as share/man/man1/whip.1.
#   scripts/make-man.sh WHIP OUT.1
set -eu
# A sanitizer build's whip runs here too: its leak report at exit (third-party, scripts/lsan.supp) is not the page's business.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
whip=$1
out=$2
include=$(mktemp)
trap 'rm -f "$include"' EXIT
{
  echo "[COMMANDS]"
  for c in $("$whip" --help | sed -n '/^Subcommands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p'); do
    echo ".SS whip $c"
    echo ".nf"
    "$whip" "$c" --help | sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"
    echo ".fi"
  done
  echo "[SEE ALSO]"
  echo "README.md and docs/index.md in the whip sources; 'whip <command> --help'."
} >"$include"
mkdir -p "$(dirname "$out")"
help2man --no-info --name="a human arm holding a whip: simulation, optimisation and the thesis studies" \
  --include="$include" --output="$out.tmp" "$whip"
mv "$out.tmp" "$out"
