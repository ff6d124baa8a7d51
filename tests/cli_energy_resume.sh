#!/bin/sh
# whip energy --out DIR --resume (issue 33): a study killed with kill -9 after
# about half its runs, then resumed, leaves the files of an uninterrupted study
# (byte for byte; the summaries' wall_s apart) and prints the same rows (the
# wall time apart). Other settings are refused naming the setting; an existing
# study is refused without --resume or --force; --resume needs --out.
# Usage: cli_energy_resume.sh WHIP
set -u
whip=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
args="energy --method release --node-counts 1:16 --duration 30 --quiet"
records() { ls "$1"/energy_release_N*.json 2>/dev/null | wc -l; }
rows() { sed 's/  [0-9.]* s$//' "$1"; }  # the text rows without their wall time
"$whip" $args --out "$dir/full" >"$dir/full.txt" || fail "uninterrupted study: exit $?"
[ "$(records "$dir/full")" -eq 16 ] || fail "the uninterrupted study left $(records "$dir/full") summaries, expected 16"
"$whip" $args --out "$dir/killed" >/dev/null 2>&1 &
pid=$!
while [ "$(records "$dir/killed")" -lt 8 ]; do
  kill -0 $pid 2>/dev/null || fail "the study ended before it could be killed"
  sleep 0.05
done
kill -9 $pid
wait $pid 2>/dev/null
kept=$(records "$dir/killed")
[ "$kept" -lt 16 ] || fail "the study had finished when it was killed"
"$whip" $args --out "$dir/killed" --resume >"$dir/killed.txt" || fail "energy --resume: exit $?"
for f in "$dir"/full/energy_*; do
  name=$(basename "$f")
  case "$name" in
    *.json) grep -v wall_s "$f" >"$dir/a"; grep -v wall_s "$dir/killed/$name" >"$dir/b" 2>/dev/null || fail "$name missing" ;;
    *) cp "$f" "$dir/a"; cp "$dir/killed/$name" "$dir/b" 2>/dev/null || fail "$name missing" ;;
  esac
  cmp -s "$dir/a" "$dir/b" || fail "killed after $kept of 16 runs and resumed: $name differs from the uninterrupted study's"
done
[ "$(rows "$dir/full.txt")" = "$(rows "$dir/killed.txt")" ] || fail "the resumed study printed other rows"
echo "ok: killed (kill -9) after $kept of 16 runs, resumed: the same files and rows"

"$whip" $args --out "$dir/full" >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "already holds an energy study: expected --resume to continue it, --force to replace it" \
  "$dir/err" || fail "an existing study without --resume: '$(cat "$dir/err")'"
"$whip" energy --method release --node-counts 1:16 --duration 20 --quiet --out "$dir/full" --resume >/dev/null \
  2>"$dir/err"
[ $? -eq 2 ] && grep -q "other settings (line 3: '# setting T 30' there, '# setting T 20' here)" "$dir/err" ||
  fail "another duration on resume: '$(cat "$dir/err")'"
"$whip" energy --quiet --out "$dir/full" --duration 30 --resume --node-counts 1:16 --method release >"$dir/again.txt" ||
  fail "the same settings in another order: exit $?"
[ "$(rows "$dir/full.txt")" = "$(rows "$dir/again.txt")" ] || fail "a finished study resumed printed other rows"
"$whip" energy --method release --node-counts 1:16 --duration 30 --quiet --out "$dir/full" --force >/dev/null ||
  fail "--force: exit $?"
"$whip" energy --method release --node-counts 2 --duration 1 --resume >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q -- "--resume without --out: expected --out DIR" "$dir/err" ||
  fail "--resume without --out: '$(cat "$dir/err")'"
[ -e "$dir/full/.lock" ] && fail "a finished study left its lock"
echo "ok: an existing study refused, another duration refused naming T, option order free, --force replaces"
