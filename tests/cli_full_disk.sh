#!/bin/sh
# Every command that writes, given an output on a device that fails writes
# (issue 13): exit 4 (I/O failure), exactly one stderr line naming the file and
# the OS error, and no truncated result file under its final name.
# A file-size limit (`ulimit -f 1`, 1 KiB) with SIGXFSZ ignored makes writes
# past 1 KiB fail with EFBIG ("File too large") as a full disk fails them with
# ENOSPC, for a non-root user too. Logs (evaluations.csv, sweep records) may
# keep their whole records; they must end with a whole line.
# Usage: cli_full_disk.sh WHIP SOURCE_DIR
whip="$1"
src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
err="$dir/stderr"
n=0

limited() {  # limited NAME PATTERN -- command...: exit 4, one error line matching PATTERN
  name=$1; pattern=$2; shift 3
  (ulimit -f 1; trap '' XFSZ; exec "$@") >/dev/null 2>"$err"
  rc=$?
  [ "$rc" -eq 4 ] || fail "$name: exit $rc, expected 4; stderr: $(cat "$err")"
  lines=$(grep -c . "$err")
  [ "$lines" -eq 1 ] && grep -q "^whip: error: .*$pattern.*File too large" "$err" ||
    fail "$name: expected one 'whip: error:' line naming '$pattern' and 'File too large', got: $(cat "$err")"
  n=$((n + 1))
}
absent() {  # absent NAME FILE...: no file under these final names, no temporary left
  name=$1; shift
  for f in "$@"; do [ ! -e "$f" ] || fail "$name left $f ($(wc -c <"$f") bytes)"; done
  leftover=$(find "$dir" -name '*.part-*' | head -n 1)
  [ -z "$leftover" ] || fail "$name left the temporary $leftover"
}
whole_lines() {  # whole_lines NAME FILE: a log that ends with a newline (or is empty)
  [ ! -s "$2" ] || [ "$(tail -c 1 "$2" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1: $2 ends with a torn record"
}

mkdir -p "$dir/full"
limited simulate "full/sim.csv" -- "$whip" simulate --whip short --duration 2 --out "$dir/full/sim.csv"
absent simulate "$dir/full/sim.csv"

limited evaluate "traj.csv" -- "$whip" evaluate --task planar --whip fitted --duration 0.5 \
  --params=-1.367,0.015,1.571,0.054,0.810 --out "$dir/full/traj.csv"
absent evaluate "$dir/full/traj.csv"

limited optimize "opt/" -- "$whip" optimize --task planar --whip short --evals 20 --quiet --out "$dir/opt"
absent optimize "$dir/opt/best.json" "$dir/opt/convergence.png"
whole_lines optimize "$dir/opt/evaluations.csv"

limited energy "energy/energy_release_N" -- "$whip" energy --method release --node-counts 3 --duration 0.5 \
  --out "$dir/energy"
absent energy "$dir/energy/energy_release_N3.csv"

limited integrators "integrators.csv" -- "$whip" integrators --nodes 3 --duration 0.2 --integrators rk4,semi-implicit-euler \
  --dts 1e-2,5e-3,2e-3,1e-3,5e-4 --repeats 1 --reference-dt 1e-4 --out "$dir/full/integrators.csv"
absent integrators "$dir/full/integrators.csv"

limited landscape "landscape.csv" -- "$whip" landscape --task planar --whip fitted --duration 0.3 --around=-1.367,0.015,1.571,0.054,0.810 \
  --vary phi_1f,D --half-width 0.05 --step 0.01 --threads 1 --quiet --out "$dir/full/landscape.csv"
whole_lines landscape "$dir/full/landscape.csv"

limited compare-optimizers "cmp/" -- "$whip" compare-optimizers --task planar --whips short --algorithms direct-l \
  --evals 40 --seeds 1 --duration 0.5 --threads 1 --quiet --out "$dir/cmp"
absent compare-optimizers "$dir/cmp/table.md" "$dir/cmp/runs.csv" "$dir/cmp/convergence.csv"

limited export-mjcf "model.xml" -- "$whip" export-mjcf --whip fitted --arm planar --out "$dir/full/model.xml"
absent export-mjcf "$dir/full/model.xml"

limited sweep "sw/" -- "$whip" sweep "$src/data/sweeps/small_landscape.json" --out "$dir/sw" --quiet
absent sweep "$dir/sw/table.csv" "$dir/sw/summary.json"
for f in $(find "$dir/sw" -type f -name '*.csv'); do whole_lines sweep "$f"; done

for cmd in modes spectrum decay-fit; do
  case $cmd in
    modes) args="--whip fitted" ;;
    spectrum) args="--nodes 3 --length 0.1 --mass 0.02 --stiffness 0.05 --damping 0.001 --duration 8 --segment-start 2 --segment-end 8 --pad-to 8192" ;;
    decay-fit) args="" ;;
  esac
  # shellcheck disable=SC2086
  limited "$cmd --plot" "$cmd/" -- "$whip" $cmd $args --plot "$dir/$cmd"
  [ -z "$(find "$dir/$cmd" -name '*.png' 2>/dev/null)" ] || fail "$cmd --plot drew a figure on a full device"
done

# animate: the plot script (Pillow) hits the limit; no movie under its final name.
"$whip" evaluate --task planar --whip fitted --duration 0.3 --params=-1.367,0.015,1.571,0.054,0.810 \
  --out "$dir/traj.csv" >/dev/null || fail "evaluate --out for animate"
mkdir -p "$dir/movie"
limited animate "movie/m.gif" -- "$whip" animate "$dir/traj.csv" --out "$dir/movie/m.gif"
[ -z "$(ls "$dir/movie")" ] || fail "animate on a full device left $(ls "$dir/movie")"

# results --markdown rewrites a file in place: on a full device the old file stays whole.
cp "$src/docs/results.md" "$dir/results.md"
limited "results --markdown" "results.md" -- "$whip" results --markdown "$dir/results.md"
cmp -s "$src/docs/results.md" "$dir/results.md" || fail "results --markdown changed the file it could not write"
absent "results --markdown"

# Standard output on a full device (a redirection into a full file system).
(ulimit -f 1; trap '' XFSZ; exec "$whip" results) >"$dir/stdout" 2>"$err"
rc=$?
[ "$rc" -eq 4 ] && [ "$(grep -c . "$err")" -eq 1 ] && grep -q "^whip: error: cannot write standard output: File too large" "$err" ||
  fail "results > full: exit $rc, expected 4 and one line naming standard output; stderr: $(cat "$err")"
n=$((n + 1))

# Every command that prints, into /dev/full (issue 33): exit 4 and one line naming standard output, checked when
# the command ends, --help and --version included (these exited 0 with nothing written).
to_dev_full() {  # to_dev_full NAME -- command...
  name=$1; shift 2
  "$@" >/dev/full 2>"$err"
  rc=$?
  [ "$rc" -eq 4 ] && [ "$(grep -c . "$err")" -eq 1 ] &&
    grep -q "^whip: error: cannot write standard output: " "$err" ||
    fail "$name >/dev/full: exit $rc, expected 4 and one line naming standard output; stderr: $(cat "$err")"
  n=$((n + 1))
}
p=--params=-1.367,0.015,1.571,0.054,0.810
to_dev_full "--version" -- "$whip" --version
to_dev_full "--help" -- "$whip" --help
to_dev_full "evaluate --help" -- "$whip" evaluate --help
to_dev_full "info --json" -- "$whip" info --whip fitted --json
to_dev_full "info" -- "$whip" info --whip short
to_dev_full "evaluate --json" -- "$whip" evaluate --task planar --whip fitted "$p" --duration 1.3 --json
to_dev_full "forward --json" -- "$whip" forward --nodes 2 --length 0.1 --mass 0.1 --q 0.1,0.2 --qd 0,0 --json
to_dev_full "simulate" -- "$whip" simulate --whip short --duration 0.1
to_dev_full "modes" -- "$whip" modes --whip short
to_dev_full "optimize --json" -- "$whip" optimize --task planar --whip fitted --duration 1.3 --evals 3 --quiet --json
to_dev_full "landscape" -- "$whip" landscape --task planar --whip fitted --duration 1.3 --around=-1.367,0.015,1.571,0.054,0.810 \
  --vary phi_1f,D --half-width 0.004 --step 0.004 --threads 1 --quiet --out "$dir/dev-full-landscape.csv"
to_dev_full "integrators" -- "$whip" integrators --nodes 3 --length 0.1 --mass 0.1 --stiffness 0.05 --duration 0.2 \
  --dts 1e-3 --repeats 1 --reference-dt 1e-4
echo "full-disk: $n commands exit 4 naming the file, with no truncated result file"
