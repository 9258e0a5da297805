#!/usr/bin/env bash
# A sweep killed with SIGKILL in the middle of a trial and rerun with --resume
# ends with exactly the trials.csv of an uninterrupted run (timing columns
# aside): no lost, duplicated or half-written rows. A second process on the
# same folder is refused while the first runs.
#   tests/scripts/kill_resume.sh PPFC_SIM SWEEP.yaml WORK_DIR TRIALS KILL_AT_ROWS
# KILL_AT_ROWS is tests/support/kill_at_rows.cpp: the sweep is killed when its
# table holds exactly 2 rows (it traces the sweep's system calls, so that the
# kill cannot come late), never after it finished.
set -euo pipefail
sim="$1"; sweep="$2"; work="$3"; trials="$4"; kill_at_rows="$5"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
rm -rf "$work"; mkdir -p "$work"
[ "$trials" -ge 4 ] || { echo "FAIL: $trials trials leave no trial after the kill" >&2; exit 1; }

"$sim" sweep "$sweep" --out "$work/whole" --trials "$trials" --jobs 2 --quiet

# while the sweep is held at its second row: a second writer must be refused
cat > "$work/second_writer.sh" <<EOF
#!/usr/bin/env bash
if '$sim' sweep '$sweep' --out '$work/killed' --trials $trials --resume --quiet 2> '$work/second.err'; then
  echo "FAIL: a second writer was let into $work/killed" >&2; exit 1
fi
grep -q "is in use by another ppfc-sim" '$work/second.err' || {
  echo "FAIL: the second writer got: \$(cat '$work/second.err')" >&2; exit 1; }
EOF
chmod +x "$work/second_writer.sh"
"$kill_at_rows" --timeout 900 --then "$work/second_writer.sh" "$work/killed/trials.csv" 2 -- \
  "$sim" sweep "$sweep" --out "$work/killed" --trials "$trials" --jobs 2 --quiet \
  > "$work/kill.txt" || { echo "FAIL: $(cat "$work/kill.txt")" >&2; exit 1; }
grep -qx "killed at 2 rows" "$work/kill.txt" || { echo "FAIL: $(cat "$work/kill.txt")" >&2; exit 1; }
before=$(($(wc -l < "$work/killed/trials.csv") - 1))
[ "$before" -eq 2 ] || { echo "FAIL: $before rows after the kill, expected 2 of $trials" >&2; exit 1; }
# a half-written row, as a kill in the middle of a write leaves it
printf '%s' "$before,12345,0.1" >> "$work/killed/trials.csv"

"$sim" sweep "$sweep" --out "$work/killed" --trials "$trials" --jobs 2 --resume --quiet

# every column the machine does not change, row for row (scripts/compare_trials.py)
/usr/bin/python3 "$root/scripts/compare_trials.py" "$work/whole/trials.csv" "$work/killed/trials.csv" \
  --sim "$sim" --label "killed after $before complete rows, resumed, against uninterrupted"
rm -rf "$work"
