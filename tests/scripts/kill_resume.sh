#!/usr/bin/env bash
# A sweep killed with SIGKILL in the middle of a trial and rerun with --resume
# ends with exactly the trials.csv of an uninterrupted run (timing columns
# aside): no lost, duplicated or half-written rows. A second process on the
# same folder is refused while the first runs.
#   tests/scripts/kill_resume.sh PPFC_SIM SWEEP.yaml WORK_DIR [TRIALS]
set -euo pipefail
sim="$1"; sweep="$2"; work="$3"; trials="${4:-6}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
rm -rf "$work"; mkdir -p "$work"

"$sim" sweep "$sweep" --out "$work/whole" --trials "$trials" --jobs 2 --quiet

# start, wait for two finished rows, refuse a second writer, then kill -9
"$sim" sweep "$sweep" --out "$work/killed" --trials "$trials" --jobs 2 --quiet &
pid=$!
for _ in $(seq 1 600); do
  # (the folder's trials.csv appears with the first finished trial)
  rows=0
  [ -f "$work/killed/trials.csv" ] && rows=$(($(wc -l < "$work/killed/trials.csv") - 1))
  [ "$rows" -ge 2 ] && break
  sleep 0.1
done
if "$sim" sweep "$sweep" --out "$work/killed" --trials "$trials" --resume --quiet 2> "$work/second.err"; then
  echo "FAIL: a second writer was let into $work/killed" >&2; kill -9 $pid; exit 1
fi
grep -q "is in use by another ppfc-sim" "$work/second.err" || {
  echo "FAIL: the second writer got: $(cat "$work/second.err")" >&2; kill -9 $pid; exit 1; }
kill -9 $pid
wait $pid 2>/dev/null || true
before=$(($(wc -l < "$work/killed/trials.csv") - 1))
# a half-written row, as a kill in the middle of a write leaves it
printf '%s' "$before,12345,0.1" >> "$work/killed/trials.csv"

"$sim" sweep "$sweep" --out "$work/killed" --trials "$trials" --jobs 2 --resume --quiet

# every column the machine does not change, row for row (scripts/compare_trials.py)
/usr/bin/python3 "$root/scripts/compare_trials.py" "$work/whole/trials.csv" "$work/killed/trials.csv" \
  --sim "$sim" --label "killed after $before complete rows, resumed, against uninterrupted"
