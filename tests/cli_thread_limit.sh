#!/bin/sh
# More threads than the system gives (issue 33): under a 2 GB address-space
# limit, 300 threads' stacks do not fit, and --threads 300 used to abort with
# "terminate called without an active exception" (exit 134) when a
# std::thread could not start. The run now goes on with the threads that
# started and writes the same table as on 2 threads. Not under the sanitizers:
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
