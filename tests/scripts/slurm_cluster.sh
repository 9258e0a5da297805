#!/usr/bin/env bash
# A sweep through scripts/slurm_sweep.sh on a real, one-node SLURM cluster
# brought up here from the Debian packages (munge, slurmctld, slurmd,
# slurm-client; scripts/setup.sh installs them), without systemd: its merged
# trials.csv must equal a single local `ppfc-sim sweep` row for row (timing
# columns aside, scripts/compare_trials.py).
#   tests/scripts/slurm_cluster.sh PPFC_SIM SWEEP.yaml REPORT [TRIALS] [SHARDS]
# Everything (munge key and socket, slurm.conf, state, spool, logs, pids, the
# sweep's folders) lives in a new folder under ${TMPDIR:-/tmp}, removed at the
# end if the test passed and kept (and named) if not, or with
# PPFC_KEEP_SLURM_TEST=1. The daemons listen on free ports other than SLURM's
# and are stopped by their process ids on exit, passed or not. The lines that
# show what ran (job ids, array, dependency, comparison, times) also go to
# REPORT, which scripts/test.sh prints, as ctest shows a passing test's
# output only with -V. Needs root (slurmd starts the jobs as their user):
# anyone else gets exit code 77, which ctest reports as skipped.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 PPFC_SIM SWEEP.yaml REPORT [TRIALS] [SHARDS]" >&2
  exit 2
fi
sim="$(realpath "$1")"; sweep="$(realpath "$2")"; report="$3"; trials="${4:-8}"; shards="${5:-4}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
: > "$report"
say() { echo "slurm_cluster: $*" | tee -a "$report"; }
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

if [ "$(id -u)" -ne 0 ]; then
  say "SKIPPED: a SLURM cluster needs root here (slurmd runs the jobs as their" \
    "submitter, munged and slurmctld as root); this runs as $(id -un) (uid $(id -u)). CI runs as root."
  exit 77
fi
export PATH="$PATH:/usr/sbin:/sbin"
for tool in munged mungekey munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo scancel python3; do
  command -v "$tool" > /dev/null ||
    { say "FAIL: $tool is missing: scripts/setup.sh installs munge, slurmctld, slurmd, slurm-client"; exit 1; }
done

dir="$(mktemp -d "${TMPDIR:-/tmp}/ppfc-slurm.XXXXXX")"
chmod 0711 "$dir" # munged wants its socket's folders searchable
conf="$dir/slurm.conf"
munge_pid=""; ctld_pid=""; slurmd_pid=""; jobs_submitted=()
slurm() { SLURM_CONF="$conf" "$@"; }
alive() { [ -n "$1" ] && kill -0 "$1" 2> /dev/null; }
stop() { # stop one daemon by its pid: TERM, then KILL after 10 s
  local pid="$1"
  alive "$pid" || return 0
  kill -TERM "$pid" 2> /dev/null || true
  for _ in $(seq 1 100); do alive "$pid" || break; sleep 0.1; done
  alive "$pid" && kill -KILL "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null || true
}
show_logs() {
  local f
  for f in "$dir"/sweep/logs/* "$dir"/log/*; do
    [ -s "$f" ] || continue
    # a daemon's stderr repeats its log file, unless it died before opening it
    [[ "$f" == *.out && -s "${f%.out}.log" ]] && continue
    echo "----- $f (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
}
cleanup() {
  local status=$? pid p
  trap - EXIT
  # our jobs first, while the controller can still cancel them
  if ((${#jobs_submitted[@]})) && alive "$ctld_pid"; then
    slurm scancel "${jobs_submitted[@]}" 2> /dev/null || true
    for _ in $(seq 1 100); do
      [ -z "$(slurm squeue -h -o %i 2> /dev/null)" ] && break
      sleep 0.1
    done
  fi
  for pid in "$slurmd_pid" "$ctld_pid" "$munge_pid"; do stop "$pid"; done
  # whatever they left (a job step's slurmstepd or its processes) carries our
  # SLURM_CONF in its environment: only those, by their ids
  for p in /proc/[0-9]*; do
    pid="${p#/proc/}"
    [ "$pid" = "$$" ] && continue
    if grep -qzxF "SLURM_CONF=$conf" "$p/environ" 2> /dev/null; then
      echo "slurm_cluster: stopping leftover process $pid: $(tr '\0' ' ' < "$p/cmdline" 2> /dev/null)" >&2
      kill -KILL "$pid" 2> /dev/null || true
    fi
  done
  if [ "$status" -eq 0 ] && [ "${PPFC_KEEP_SLURM_TEST:-0}" != 1 ]; then
    rm -rf "$dir"
  else
    echo "slurm_cluster: kept $dir" >&2
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
fail() { say "FAIL: $*"; show_logs; exit 1; }

# --- munge, by hand, on its own socket
start=$(now)
mkdir -p "$dir/munge" "$dir/log" "$dir/run" "$dir/state" "$dir/spool"
chmod 0711 "$dir/munge"
socket="$dir/munge/munge.socket"
mungekey --create --keyfile="$dir/munge/munge.key" 2> "$dir/log/mungekey.err" ||
  fail "mungekey: $(cat "$dir/log/mungekey.err")"
chmod 0400 "$dir/munge/munge.key"
munged --foreground --force --socket="$socket" --key-file="$dir/munge/munge.key" \
  --log-file="$dir/log/munged.log" --pid-file="$dir/run/munged.pid" \
  --seed-file="$dir/munge/munged.seed" > "$dir/log/munged.out" 2>&1 &
munge_pid=$!
for _ in $(seq 1 100); do
  [ -S "$socket" ] && munge -n -S "$socket" 2> /dev/null | unmunge -S "$socket" > /dev/null 2>&1 && break
  alive "$munge_pid" || fail "munged exited: $(cat "$dir/log/munged.out")"
  sleep 0.1
done
munge -n -S "$socket" | unmunge -S "$socket" > /dev/null 2>&1 || fail "munged does not answer on $socket"

# --- slurm.conf: this node as slurmd -C sees it, free ports away from 6817/6818
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*(x.getsockname()[1] for x in s))')
node_line="$(slurmd -C | head -n 1)"
node="$(sed -n 's/^NodeName=\([^ ]*\).*/\1/p' <<< "$node_line")"
[ -n "$node" ] || fail "slurmd -C printed no NodeName: $node_line"
cat > "$conf" <<EOF
# a one-node test cluster (tests/scripts/slurm_cluster.sh)
ClusterName=ppfctest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
MinJobAge=3600
SlurmdTimeout=30
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

# (simple commands, so that $! is the daemon's own pid)
SLURM_CONF="$conf" slurmctld -D -i > "$dir/log/slurmctld.out" 2>&1 &
ctld_pid=$!
SLURM_CONF="$conf" slurmd -D > "$dir/log/slurmd.out" 2>&1 &
slurmd_pid=$!
state=""
for _ in $(seq 1 300); do
  alive "$ctld_pid" || fail "slurmctld exited"
  alive "$slurmd_pid" || fail "slurmd exited"
  state="$(slurm sinfo -h -n "$node" -o %T 2> /dev/null || true)"
  [ "$state" = idle ] && break
  sleep 0.1
done
[ "$state" = idle ] || fail "node $node is '$state', not idle, after 30 s"
say "cluster up in $(since "$start") s (munged, slurmctld $ctld_pid and slurmd $slurmd_pid on ports" \
  "$ctld_port/$slurmd_port, node $node idle: ${node_line#NodeName=* })"

# --- the sweep through scripts/slurm_sweep.sh
# submit TASKS [slurm_sweep.sh options...]: submits, prints what SLURM has,
# waits until the array's TASKS tasks and the merge ended (no sacct without
# accounting: scontrol keeps them for MinJobAge), fails unless all completed;
# sets array_id, merge_id and elapsed
submit_and_wait() {
  local tasks="$1" submitted records states
  shift
  submitted=$(now)
  slurm env PPFC_SIM="$sim" "$root/scripts/slurm_sweep.sh" "$sweep" "$dir/sweep" "$shards" \
    --trials "$trials" "$@" > "$dir/submit.out" 2>&1 ||
    { cat "$dir/submit.out" >&2; fail "slurm_sweep.sh failed"; }
  sed 's/^/slurm_sweep.sh: /' "$dir/submit.out" | tee -a "$report"
  array_id="$(awk '$1 == "shards:" { sub(",", "", $3); print $3 }' "$dir/submit.out")"
  merge_id="$(awk '$1 == "merge:" { sub(",", "", $3); print $3 }' "$dir/submit.out")"
  [[ "$array_id" =~ ^[0-9]+$ && "$merge_id" =~ ^[0-9]+$ ]] || fail "no job ids in slurm_sweep.sh's output"
  jobs_submitted+=("$array_id" "$merge_id")
  say "SLURM has job $array_id with $(slurm scontrol show job "$array_id" | grep -o 'ArrayTaskId=[^ ]*' | head -n 1)" \
    "and the merge job $merge_id with $(slurm scontrol show job "$merge_id" | grep -o 'Dependency=[^ ]*')"
  local final='^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED)$'
  local deadline=$(($(date +%s) + 300))
  while :; do
    records="$(slurm scontrol -o show job "$array_id" 2> /dev/null; slurm scontrol -o show job "$merge_id" 2> /dev/null)"
    states="$(grep -o 'JobState=[A-Z_]*' <<< "$records" | cut -d= -f2)"
    [ "$(grep -c . <<< "$states")" -eq $((tasks + 1)) ] && ! grep -qvE "$final" <<< "$states" && break
    if ! alive "$ctld_pid" || ! alive "$slurmd_pid"; then fail "a SLURM daemon exited while the jobs ran"; fi
    [ "$(date +%s)" -lt "$deadline" ] || { echo "$records" >&2; fail "the jobs did not end in 300 s"; }
    sleep 0.5
  done
  elapsed="$(since "$submitted")"
  while read -r record; do
    say "  $(grep -oE '(JobId|ArrayJobId|ArrayTaskId|JobName|JobState|ExitCode|RunTime)=[^ ]*' <<< "$record" | tr '\n' ' ')"
  done <<< "$records"
  if grep -vq '^COMPLETED$' <<< "$states"; then fail "a job did not complete (above)"; fi
}
compare() { # the merged trials.csv against the local single run's
  python3 "$root/scripts/compare_trials.py" "$dir/single/trials.csv" "$dir/sweep/merged/trials.csv" \
    --label "$1" --sim "$sim" > "$dir/compare.out" 2>&1 || { say "$(cat "$dir/compare.out")"; fail "$1 differ"; }
  say "$(cat "$dir/compare.out")"
}

submit_and_wait "$shards"
say "array of $shards shards and the merge done in $elapsed s after submission ($trials trials)"

# --- the same sweep in one local process, and the comparison
local_start=$(now)
"$sim" sweep "$sweep" --out "$dir/single" --trials "$trials" --quiet > "$dir/single.out" 2>&1 ||
  [ $? -eq 1 ] || fail "the local sweep failed: $(cat "$dir/single.out")"
say "local single run: $(tail -n 1 "$dir/single.out") ($(since "$local_start") s)"
compare "local single run and SLURM's merged shards"

# --- a shard that died after its first trial, resubmitted on its own (--only)
# as a user would: it keeps that trial, runs the rest, and a new merge follows
cut_shard="$dir/sweep/shard_1"
[ "$(grep -c . "$cut_shard/trials.csv")" -ge 3 ] || fail "shard 1 has fewer than 2 trials to cut"
head -n 2 "$cut_shard/trials.csv" > "$cut_shard/trials.cut" && mv "$cut_shard/trials.cut" "$cut_shard/trials.csv"
rm "$cut_shard/summary.json"
submit_and_wait 1 --only 1
say "shard 1 resubmitted: $(grep -h 'trials run' "$dir/sweep/logs/shard_1.$array_id.log")," \
  "merged again $elapsed s after submission"
compare "local single run and the merge after resubmitting shard 1"
say "passed in $(since "$start") s"
