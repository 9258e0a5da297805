#!/usr/bin/env bash
# The SLURM layout on one machine: SHARDS background processes, one shard
# each, then the merge; with --compare also a single run of the same sweep,
# and a row-by-row comparison of the two trials.csv without timing columns
# (scripts/compare_trials.py).
#   scripts/local_shards.sh SWEEP.yaml OUT_DIR SHARDS [--compare] [--trials N]
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SWEEP.yaml OUT_DIR SHARDS [--compare] [--trials N]" >&2
  exit 2
fi
sweep="$1"; out="$2"; shards="$3"; shift 3
compare=0; extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --compare) compare=1 ;;
    --trials) extra+=(--trials "$2"); shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sim="${PPFC_BUILD_DIR:-$root/build}/app/ppfc-sim"
mkdir -p "$out"
pids=(); dirs=()
for ((i = 0; i < shards; ++i)); do
  "$sim" sweep "$sweep" --out "$out/shard_$i" --shard "$i/$shards" --jobs 1 --quiet "${extra[@]}" &
  pids+=($!); dirs+=("$out/shard_$i")
done
status=0
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
"$sim" merge "${dirs[@]}" --out "$out/merged"
if [ "$compare" = 1 ]; then
  "$sim" sweep "$sweep" --out "$out/single" --quiet "${extra[@]}" || status=1
  /usr/bin/python3 "$root/scripts/compare_trials.py" "$out/single/trials.csv" "$out/merged/trials.csv" \
    --sim "$sim" || status=1
fi
exit $status
