#!/usr/bin/env bash
# A sweep on a SLURM cluster: one shard per array task, merged at the end.
#   scripts/slurm_sweep.sh SWEEP.yaml OUT_DIR SHARDS [sbatch options...]
# Each task runs `ppfc-sim sweep SWEEP --out OUT_DIR/shard_I --shard I/SHARDS
# --resume` (so a requeued task continues where it stopped) on the cores
# SLURM gave it; a job that depends on the whole array merges the shards into
# OUT_DIR/merged. Trials depend only on the sweep seed and their index, so the
# merged trials.csv equals a single-machine run row for row (timing columns
# aside). The build must be on a filesystem the nodes share (scripts/setup.sh).
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SWEEP.yaml OUT_DIR SHARDS [sbatch options...]" >&2
  exit 2
fi
sweep="$(realpath "$1")"; out="$(realpath -m "$2")"; shards="$3"; shift 3
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sim="${PPFC_BUILD_DIR:-$root/build}/app/ppfc-sim"
[ -x "$sim" ] || { echo "$sim not built: run scripts/setup.sh first" >&2; exit 2; }
mkdir -p "$out/logs"

array_id=$(sbatch --parsable --job-name=ppfc-sweep --array=0-$((shards - 1)) \
  --output="$out/logs/shard_%a.log" "$@" --wrap \
  "\"$sim\" sweep \"$sweep\" --out \"$out/shard_\${SLURM_ARRAY_TASK_ID}\" \
     --shard \${SLURM_ARRAY_TASK_ID}/$shards --jobs \${SLURM_CPUS_PER_TASK:-0} --resume --quiet")
dirs=""
for ((i = 0; i < shards; ++i)); do dirs="$dirs \"$out/shard_$i\""; done
merge_id=$(sbatch --parsable --job-name=ppfc-merge --dependency=afterok:"$array_id" \
  --output="$out/logs/merge.log" --wrap "\"$sim\" merge $dirs --out \"$out/merged\"")
echo "submitted shards as job $array_id and the merge as job $merge_id; results in $out/merged"
