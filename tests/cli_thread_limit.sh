#!/bin/sh
# More threads than the system gives (issue 33): under a 2 GB address-space
# limit, 300 threads' stacks do not fit, and --threads 300 used to abort with
# "terminate called without an active exception" (exit 134) when a
# std::thread could not start. The run now goes on with the threads that
# started and writes the same table as on 2 threads. A huge --threads is
# clamped to the work items with one warning line. Not under the sanitizers:
# ASan's shadow memory does not fit in such a limit. Usage: cli_thread_limit.sh WHIP
whip="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
land() {
  "$whip" landscape --task planar --whip fitted --duration 1.2 --around=-1.367,0.015,1.571,0.054,0.810 --vary phi_1f,D \
    --half-width 0.004 --step 0.004 --quiet "$@"
}
land --threads 2 --out "$dir/two.csv" > /dev/null || { echo "FAIL: 2 threads: exit $?"; exit 1; }
(ulimit -v 2000000; land --threads 300 --out "$dir/many.csv") > "$dir/out" 2> "$dir/err"
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: --threads 300 under ulimit -v 2000000: exit $rc: $(cat "$dir/err")"; exit 1; }
grep -v '^#' "$dir/two.csv" > "$dir/a"
grep -v '^#' "$dir/many.csv" > "$dir/b"
cmp -s "$dir/a" "$dir/b" || { echo "FAIL: the table on 300 threads differs from the one on 2"; exit 1; }
echo "ok: --threads 300 under a 2 GB limit: exit 0, the 2-thread table"
# --threads is clamped to the work items (9 grid points), with one warning line.
land --threads 100000 --out "$dir/huge.csv" > /dev/null 2> "$dir/err" || { echo "FAIL: --threads 100000: exit $?"; exit 1; }
[ "$(grep -c . "$dir/err")" -eq 1 ] && grep -q "^whip: warning: --threads 100000: ran on 9 (at most one per work item" "$dir/err" ||
  { echo "FAIL: --threads 100000: expected one warning line, got: $(cat "$dir/err")"; exit 1; }
grep -v '^#' "$dir/huge.csv" > "$dir/c"
cmp -s "$dir/a" "$dir/c" || { echo "FAIL: the table on 100000 threads differs from the one on 2"; exit 1; }
# The memory budget respects the address-space limit: a 9 GB trajectory under ulimit -v 3000000 is refused up
# front (exit 2, one line), not a std::bad_alloc (exit 1).
(ulimit -v 3000000; "$whip" simulate --whip fitted --angle 0.3 --duration 2000 --sample-rate 1e4 --out "$dir/big.csv") \
  > /dev/null 2> "$dir/err"
rc=$?
[ $rc -eq 2 ] && grep -q "exceeds the memory budget of 1.5. GB (half this machine's memory, or of its address-space" "$dir/err" ||
  { echo "FAIL: a 9 GB trajectory under ulimit -v 3000000: exit $rc: $(cat "$dir/err")"; exit 1; }
echo "ok: under ulimit -v 3000000 the memory budget is 1.5 GB: a 9 GB trajectory is refused with exit 2"
echo "ok: --threads 100000: clamped to the 9 points with one warning, the 2-thread table"
