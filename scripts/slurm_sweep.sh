#!/usr/bin/env bash
# A sweep on a SLURM cluster: one shard per array task, merged at the end.
#   scripts/slurm_sweep.sh SWEEP.yaml OUT_DIR SHARDS [--trials N] [--cpus-per-task C]
#                          [--only LIST] [sbatch options...]
# Task I of the array runs `ppfc-sim sweep SWEEP --out OUT_DIR/shard_I
# --shard I/SHARDS --jobs C --resume` (a requeued or resubmitted task keeps the
# trials it finished and runs the rest); a job that depends on the whole array
# (--dependency=afterok) merges the shards into OUT_DIR/merged. Trials depend
# only on the sweep seed and their index, so the merged trials.csv equals a
# single-machine run row for row (timing columns aside;
# tests/scripts/slurm_cluster.sh checks it on a one-node cluster). The build,
# the sweep's files and OUT_DIR must be on a filesystem the nodes share.
set -euo pipefail

usage() {
  cat <<EOF
usage: $0 SWEEP.yaml OUT_DIR SHARDS [options] [sbatch options...]
  submits a job array of SHARDS tasks, task I running shard I/SHARDS of the
  sweep into OUT_DIR/shard_I, and a merge job into OUT_DIR/merged that starts
  once every task ended with exit code 0 (--dependency=afterok)
options:
  --trials N            the sweep's first N trials (default: the file's trials:)
  --cpus-per-task C, -c C
                        cores per shard: asked of SLURM and used as its --jobs
                        (default 1; the merge job always asks for 1)
  --only LIST           submit only these array tasks, in sbatch's --array
                        syntax (3, 1,4 or 0-2), and a new merge job: resubmits
                        failed shards, which keep their finished trials (--resume);
                        give the same SWEEP, OUT_DIR, SHARDS and --trials as before
  -h, --help            this text
  any other option goes to both sbatch calls (--partition, --account, --time, --qos ...)
environment: PPFC_SIM (the ppfc-sim binary; default \$PPFC_BUILD_DIR/app/ppfc-sim,
  PPFC_BUILD_DIR defaulting to build/ in the checkout)
prints the job ids it submitted; logs go to OUT_DIR/logs/
EOF
}

if [ $# -ge 1 ] && { [ "$1" = -h ] || [ "$1" = --help ]; }; then usage; exit 0; fi
if [ $# -lt 3 ]; then usage >&2; exit 2; fi
fail() { echo "slurm_sweep: $*" >&2; exit 2; }
positive() { [[ "$1" =~ ^[1-9][0-9]*$ ]] || fail "$2 must be a positive integer, found '$1'"; }

[ -f "$1" ] || fail "no sweep file $1"
sweep="$(realpath "$1")"; out="$(realpath -m "$2")"; shards="$3"; shift 3
positive "$shards" SHARDS
# sbatch reads % and \ in --output as file name patterns
case "$out" in *%* | *\\* | *$'\n'*) fail "OUT_DIR must not contain %, \\ or a newline: $out" ;; esac

trials=(); cpus=1; only=""; sbatch_options=()
while [ $# -gt 0 ]; do
  case "$1" in
    --trials) [ $# -ge 2 ] || fail "--trials needs a value"; positive "$2" --trials
      trials=(--trials "$2"); shift ;;
    --trials=*) positive "${1#*=}" --trials; trials=(--trials "${1#*=}") ;;
    --cpus-per-task | -c) [ $# -ge 2 ] || fail "$1 needs a value"; positive "$2" "$1"
      cpus="$2"; shift ;;
    --cpus-per-task=*) positive "${1#*=}" --cpus-per-task; cpus="${1#*=}" ;;
    --only) [ $# -ge 2 ] || fail "--only needs a value"; only="$2"; shift ;;
    --only=*) only="${1#*=}" ;;
    --array | --array=* | -a | --dependency | --dependency=* | -d | --wrap | --wrap=*)
      fail "$1 is set by this script (see --only)" ;;
    -h | --help) usage; exit 0 ;;
    *) sbatch_options+=("$1") ;;
  esac
  shift
done
array="0-$((shards - 1))"
if [ -n "$only" ]; then
  [[ "$only" =~ ^[0-9]+(-[0-9]+)?(,[0-9]+(-[0-9]+)?)*$ ]] ||
    fail "--only: expected task indices like 3, 1,4 or 0-2, found '$only'"
  for i in $(tr ',-' '  ' <<< "$only"); do
    [ "$((10#$i))" -lt "$shards" ] || fail "--only: task $i does not exist with $shards shards"
  done
  array="$only"
fi

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sim="$(realpath -m "${PPFC_SIM:-${PPFC_BUILD_DIR:-$root/build}/app/ppfc-sim}")"
[ -x "$sim" ] || fail "$sim not built: run scripts/setup.sh first (or set PPFC_SIM)"
command -v sbatch > /dev/null || fail "sbatch not found: this needs a SLURM client (slurm-client)"
name="$(basename "$sweep" .yaml)"; name="${name//[^A-Za-z0-9._-]/_}"
mkdir -p "$out/logs"

# The job scripts, with every path quoted for bash (sbatch keeps a copy of
# each, so the jobs never read this file).
printf -v shard_args '%q ' "$sim" sweep "$sweep" "${trials[@]}"
shard_script="#!/usr/bin/env bash
set -euo pipefail
i=\"\$SLURM_ARRAY_TASK_ID\"
echo \"shard \$i/$shards of $name on \$(hostname), job \$SLURM_ARRAY_JOB_ID task \$i, \${SLURM_CPUS_PER_TASK:-1} cores\"
status=0
${shard_args}--out $(printf %q "$out")/shard_\"\$i\" --shard \"\$i/$shards\" \\
  --jobs \"\${SLURM_CPUS_PER_TASK:-1}\" --resume --quiet || status=\$?
# 1: every trial has its row, some did not complete (their outcome says why):
# the shard is done. Anything else (bad input, a crash, a kill) fails the task.
if [ \"\$status\" -eq 1 ]; then
  echo \"shard \$i: some trials did not complete (outcome in trials.csv); the shard is done\"
  status=0
fi
exit \"\$status\"
"
dirs=()
for ((i = 0; i < shards; ++i)); do dirs+=("$out/shard_$i"); done
printf -v merge_args '%q ' "$sim" merge "${dirs[@]}" --out "$out/merged"
printf -v shard_dirs '%q ' "${dirs[@]}"
printf -v resubmit '%q ' "$root/scripts/slurm_sweep.sh" "$sweep" "$out" "$shards" "${trials[@]}" \
  --cpus-per-task "$cpus" "${sbatch_options[@]}"
merge_script="#!/usr/bin/env bash
set -euo pipefail
# a shard writes summary.json when it ran all its trials; a shard resubmitted
# on its own (--only) must not leave another one's half in the merge
missing=()
i=0
for d in ${shard_dirs}; do
  [ -f \"\$d/summary.json\" ] || missing+=(\"\$i\")
  i=\$((i + 1))
done
if [ \${#missing[@]} -gt 0 ]; then
  list=\$(IFS=,; echo \"\${missing[*]}\")
  echo \"merge: shards \$list have not finished; resubmit them: ${resubmit}--only \$list\" >&2
  exit 1
fi
${merge_args}
"

submit() { # sbatch's job id, or the script's exit with sbatch's message
  local id
  id=$(sbatch --parsable "$@") || return 1
  echo "${id%%;*}" # --parsable prints id[;cluster]
}
# a job array whose tasks may fail: the merge is cancelled then, not left pending
array_id=$(submit --job-name="ppfc-$name" --array="$array" --cpus-per-task="$cpus" \
  --chdir="$out" --output="$out/logs/shard_%a.%A.log" "${sbatch_options[@]}" <<< "$shard_script") ||
  { echo "slurm_sweep: sbatch refused the shards (above); nothing was submitted" >&2; exit 1; }
echo "shards: job $array_id, --array=$array of $shards shards, $cpus core(s) each," \
  "logs $out/logs/shard_<I>.$array_id.log"
merge_id=$(submit --job-name="ppfc-$name-merge" --dependency="afterok:$array_id" \
  --kill-on-invalid-dep=yes --cpus-per-task=1 --chdir="$out" \
  --output="$out/logs/merge.%j.log" "${sbatch_options[@]}" <<< "$merge_script") || {
  echo "slurm_sweep: the shards are job $array_id, but sbatch refused the merge (above):" \
    "scancel $array_id, or merge when they are done: ${merge_args}" >&2
  exit 1
}
echo "merge: job $merge_id, --dependency=afterok:$array_id, into $out/merged," \
  "log $out/logs/merge.$merge_id.log"
echo "if a shard fails, the merge is cancelled; resubmit it (and a new merge): ${resubmit}--only I"
