#!/bin/sh
# whip sweep under MPI (issue 18): mpirun -np 2 on localhost gives the same
# merged table as one thread, byte for byte apart from the timing column.
# Running as root (CI) needs the OMPI_ALLOW_RUN_AS_ROOT variables; in
# containers the vader transport's single-copy mechanism may be unavailable.
# Usage: cli_sweep_mpi.sh WHIP SPEC MPIRUN
set -u
whip=$1
spec=$2
mpirun=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
strip() { sed 's/,[^,]*$//' "$1"; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
"$whip" sweep "$spec" --out "$dir/t1" --threads 1 --quiet >/dev/null || fail "threads 1: exit $?"
"$mpirun" -np 2 --oversubscribe "$whip" sweep "$spec" --out "$dir/mpi" --quiet >"$dir/out" 2>&1 ||
  fail "mpirun -np 2: exit $?: $(tail -5 "$dir/out")"
strip "$dir/mpi/table.csv" | cmp -s - "$(strip "$dir/t1/table.csv" >"$dir/t1.csv"; echo "$dir/t1.csv")" ||
  fail "mpirun -np 2: the table differs from 1 thread's"
ranks=$(ls "$dir"/mpi/records | sed 's/-w.*//' | sort -u | wc -l)
[ "$ranks" -eq 2 ] || fail "records from $ranks rank(s): expected both ranks to compute points"
echo "ok: mpirun -np 2 gives 1 thread's table; both ranks computed points"
