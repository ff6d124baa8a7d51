#!/bin/sh
# The exit-code table (docs/cli.md, apps/cli/exit_codes.hpp) at the command line, and
# the provenance of result files. Run by ctest: cli_exit_codes.sh WHIP [mujoco]
#   0 success, 2 bad input, 4 a write that fails during the run (a file-size
#   limit, `ulimit -f`, makes writes fail with EFBIG as a full disk would, for
#   a non-root user too), 5 a cross-check whose verdict is NOT met (MuJoCo
#   builds), and equal settings hashes for equal settings.
whip="$1"
mujoco="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
err="$dir/stderr"

expect() {  # expect CODE DESCRIPTION -- command...
  code=$1; what=$2; shift 3
  "$@" >"$dir/stdout" 2>"$err"
  rc=$?
  [ "$rc" -eq "$code" ] || fail "$what: exit $rc, expected $code; stderr: $(cat "$err")"
}
one_error_line() {  # one_error_line DESCRIPTION PATTERN
  [ "$(wc -l <"$err")" -eq 1 ] && grep -q "^whip: error: .*$2" "$err" ||
    fail "$1: expected one 'whip: error:' line naming '$2', got: $(cat "$err")"
}

# --version names the version, git describe and the optional parts.
expect 0 "--version" -- "$whip" --version
grep -q "^whip [0-9]" "$dir/stdout" && grep -q "MuJoCo 2.2 cross-check: " "$dir/stdout" ||
  fail "--version: $(cat "$dir/stdout")"

# 2: an output path that cannot be created when the run starts.
touch "$dir/regular"
expect 2 "--out under a regular file" -- "$whip" simulate --whip short --duration 0.1 --out "$dir/regular/sim.csv"
one_error_line "--out under a regular file" "regular/sim.csv"

# 4: writes that fail during the run, with no file left under the final name.
mkdir -p "$dir/full"
(ulimit -f 1; trap '' XFSZ; exec "$whip" simulate --whip short --duration 2 --out "$dir/full/sim.csv") \
  >/dev/null 2>"$err"
rc=$?
[ "$rc" -eq 4 ] || fail "simulate into a full device: exit $rc, expected 4; stderr: $(cat "$err")"
one_error_line "simulate into a full device" "full/sim.csv.*File too large"
[ -z "$(ls "$dir/full")" ] || fail "simulate into a full device left $(ls "$dir/full")"

(ulimit -f 1; trap '' XFSZ; exec "$whip" optimize --task planar --whip short --evals 20 --quiet --out "$dir/opt") \
  >/dev/null 2>"$err"
rc=$?
[ "$rc" -eq 4 ] || fail "optimize into a full device: exit $rc, expected 4; stderr: $(cat "$err")"
one_error_line "optimize into a full device" "cannot write .*/opt/"
[ ! -e "$dir/opt/best.json" ] || fail "optimize into a full device wrote best.json"

# Provenance: the same settings give the same hash, another damping another one.
hash_of() { sed -n 's/.*"settings_hash": *"\([0-9a-f]*\)".*/\1/p' "$1/best.json"; }
expect 0 "optimize run 1" -- "$whip" optimize --task planar --evals 3 --quiet --out "$dir/a"
expect 0 "optimize run 2" -- "$whip" optimize --task planar --evals 3 --quiet --out "$dir/b"
expect 0 "optimize run 3" -- "$whip" optimize --task planar --evals 3 --quiet --damping 0.01 --out "$dir/c"
ha=$(hash_of "$dir/a"); hb=$(hash_of "$dir/b"); hc=$(hash_of "$dir/c")
[ -n "$ha" ] && [ "$ha" = "$hb" ] || fail "equal settings, hashes '$ha' and '$hb'"
[ "$ha" != "$hc" ] || fail "--damping 0.01 kept the hash $ha"
head -n 1 "$dir/a/evaluations.csv" | grep -q "^# whip [0-9][^ ]* [^ ]* schema_version=1 settings=$ha\$" ||
  fail "evaluations.csv provenance line: $(head -n 1 "$dir/a/evaluations.csv")"

if [ "$mujoco" = mujoco ]; then
  # 0: the cross-check of the fitted whip's task meets its bounds; 5: a bound
  # far below round-off is not met (the report is still printed).
  expect 0 "crosscheck --task planar --whip fitted" -- \
    "$whip" crosscheck --task planar --whip fitted --states 10 --no-timing --json
  grep -q '"qacc_and_M":true' "$dir/stdout" || fail "crosscheck verdict: $(cat "$dir/stdout")"
  expect 5 "crosscheck --tolerance 1e-30" -- \
    "$whip" crosscheck --task planar --whip fitted --states 10 --no-timing --json --tolerance 1e-30
  one_error_line "crosscheck --tolerance 1e-30" "NOT met"
  grep -q '"qacc_and_M":false' "$dir/stdout" || fail "crosscheck report missing: $(cat "$dir/stdout")"
fi
echo "exit codes and provenance: ok"
