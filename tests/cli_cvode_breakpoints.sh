#!/bin/sh
# CVODE stops at every breakpoint exactly (issue 31): the movement's end
# t0 + D, t0 and the output times, equal up to round-off for D = 0.6, 0.7 and
# 0.5245 with t0 = 0.1, never give CV_TOO_CLOSE. The grid D = 0.4, 0.45, ..., 1.2
# with those three, at the default t0 and at t0 = 0.05 and 0.3; and simulate at
# 300 samples a second. Run by ctest: cli_cvode_breakpoints.sh WHIP
whip="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
runs=0
for t0 in default 0.05 0.3; do
  for D in 0.4 0.45 0.5 0.5245 0.55 0.6 0.65 0.7 0.75 0.8 0.85 0.9 0.95 1.0 1.05 1.1 1.15 1.2; do
    set -- evaluate --task planar --whip fitted --integrator cvode "--params=-1.367,0.015,1.571,0.054,$D" --json
    [ "$t0" = default ] || set -- "$@" --t0 "$t0"
    runs=$((runs + 1))
    if ! "$whip" "$@" > "$dir/out.json" 2> "$dir/err"; then
      echo "FAIL: whip $*: exit $?: $(cat "$dir/err")" >&2
      failures=$((failures + 1))
    elif ! grep -q '"L_star":[0-9]' "$dir/out.json"; then
      echo "FAIL: whip $*: no finite L*: $(cat "$dir/out.json")" >&2
      failures=$((failures + 1))
    fi
  done
done
runs=$((runs + 1))
if ! "$whip" simulate --whip fitted --integrator cvode --duration 1 --angle 0.3 --sample-rate 300 --out "$dir/sim.csv" \
    > /dev/null 2> "$dir/err"; then
  echo "FAIL: simulate --integrator cvode --sample-rate 300: $(cat "$dir/err")" >&2
  failures=$((failures + 1))
elif [ "$(wc -l < "$dir/sim.csv")" -lt 301 ]; then
  echo "FAIL: simulate --sample-rate 300 wrote $(wc -l < "$dir/sim.csv") lines: expected 301 samples and a header" >&2
  failures=$((failures + 1))
fi
echo "$((runs - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
