#!/bin/sh
# A signal while a result file is being written (issue 33): SIGINT or SIGTERM
# to `simulate` or `evaluate`, which do not poll for interrupts, exits at once
# with 128 + the signal and leaves no NAME.part-PID temporary and no file
# under the final name. Usage: cli_signal_temporaries.sh WHIP
set -u
whip=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# signal_during_write NAME SIGNAL CODE OUT -- command...: the signal once OUT's temporary exists.
signal_during_write() {
  name=$1 sig=$2 code=$3 out=$4
  shift 5
  "$@" >/dev/null 2>"$dir/err" &
  pid=$!
  tries=0
  while [ -z "$(ls "$out".part-* 2>/dev/null)" ]; do
    kill -0 $pid 2>/dev/null || fail "$name ended before its temporary appeared: $(cat "$dir/err")"
    tries=$((tries + 1))
    [ $tries -lt 2000 ] || fail "$name: no temporary after 100 s"
    sleep 0.05
  done
  kill -"$sig" $pid
  wait $pid
  rc=$?
  [ $rc -eq "$code" ] || fail "$name after SIG$sig: exit $rc, expected $code"
  left=$(ls "$dir" | grep -v '^err$')
  [ -z "$left" ] || fail "$name after SIG$sig left: $left"
  echo "ok: $name: SIG$sig while writing: exit $rc, nothing left"
}
signal_during_write simulate INT 130 "$dir/sim.csv" -- \
  "$whip" simulate --whip fitted --duration 100 --sample-rate 3000 --angle 0.3 --out "$dir/sim.csv"
signal_during_write evaluate TERM 143 "$dir/traj.csv" -- \
  "$whip" evaluate --task planar --whip fitted --params=-1.367,0.015,1.571,0.054,0.810 --duration 200 \
  --out "$dir/traj.csv" --sample-rate 5000
