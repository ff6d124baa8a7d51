#!/bin/sh
# whip sweep (issue 18): the same merged table from 1, 2 and 3 threads; a run
# killed with kill -9 halfway and resumed loses no point and duplicates none,
# and merges to the same table; bad specs exit 2 naming the field.
# Usage: cli_sweep.sh WHIP SPEC
set -u
whip=$1
spec=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# The table without its timing column (wall_s, the last).
strip() { sed 's/,[^,]*$//' "$1"; }

for t in 1 2 3; do
  "$whip" sweep "$spec" --out "$dir/t$t" --threads "$t" --quiet >/dev/null || fail "threads $t: exit $?"
done
strip "$dir/t1/table.csv" >"$dir/t1.csv"
n=$(($(wc -l <"$dir/t1.csv") - 2))
[ "$n" -gt 50 ] || fail "the table has $n rows: expected the spec's points"
for t in 2 3; do
  strip "$dir/t$t/table.csv" | cmp -s - "$dir/t1.csv" || fail "threads $t: the table differs from 1 thread's"
done
echo "ok: $n points, the same table from 1, 2 and 3 threads"

# kill -9 halfway, then --resume.
"$whip" sweep "$spec" --out "$dir/k" --threads 2 --quiet >/dev/null 2>&1 &
pid=$!
while :; do
  have=$(cat "$dir"/k/records/*.jsonl 2>/dev/null | wc -l)
  [ "$have" -ge $((n / 2)) ] && break
  kill -0 $pid 2>/dev/null || fail "the run ended before it could be killed"
  sleep 0.05
done
kill -9 $pid
wait $pid 2>/dev/null
[ -e "$dir/k/table.csv" ] && fail "the killed run wrote a table"
"$whip" sweep --merge "$dir/k" >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "have no record" "$dir/err" || fail "merging the killed run: expected exit 2 naming the missing points"
"$whip" sweep "$spec" --out "$dir/k" --quiet >/dev/null 2>"$dir/err"
[ $? -eq 2 ] && grep -q "expected resume" "$dir/err" || fail "rerunning without --resume: expected exit 2, '$(cat "$dir/err")'"
"$whip" sweep "$spec" --out "$dir/k" --threads 2 --resume --json --quiet >"$dir/resume.json" || fail "--resume: exit $?"
grep -q '"skipped":' "$dir/resume.json" || fail "--resume printed no summary"
strip "$dir/k/table.csv" | cmp -s - "$dir/t1.csv" || fail "killed and resumed: the table differs from the uninterrupted run's"
rows=$(cat "$dir"/k/records/*.jsonl | grep -c '"index"')
echo "ok: killed at $have records, resumed to the same table ($rows complete records in the shards)"

# Bad specs: exit 2, one line naming the field.
bad() {  # NAME JSON EXPECTED
  printf '%s' "$2" >"$dir/bad.json"
  "$whip" sweep "$dir/bad.json" --out "$dir/bad_$1" --quiet >/dev/null 2>"$dir/err"
  rc=$?
  [ $rc -eq 2 ] && [ "$(wc -l <"$dir/err")" -eq 1 ] && grep -q "$3" "$dir/err" || fail "$1: exit $rc, '$(cat "$dir/err")'"
}
task='"task": {"task": "planar", "whip": "fitted"}'
bad unknown_parameter "{$task, \"parameters\": [{\"name\": \"phi_9\", \"from\": 0, \"to\": 1, \"count\": 2}]}" "parameters\[0\].name' 'phi_9' is unknown"
bad empty_range "{$task, \"parameters\": [{\"name\": \"D\", \"from\": 0.8, \"to\": 0.8, \"count\": 3}]}" "parameter 'D' range \[0.8, 0.8\] is empty"
bad negative_count "{$task, \"parameters\": [{\"name\": \"D\", \"from\": 0.5, \"to\": 0.8, \"count\": -3}]}" "parameters\[0\].count' -3"
bad missing_field "{$task, \"parameters\": [{\"name\": \"D\", \"from\": 0.5, \"count\": 3}]}" "parameters\[0\].to' is missing"
bad unknown_field "{$task, \"parameter\": []}" "field 'parameter' is unknown"
bad no_parameters "{$task}" "field 'parameters' is missing"
echo "ok: bad specs exit 2 naming the field"
