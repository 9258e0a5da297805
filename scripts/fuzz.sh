#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ and
# runs each input kind the tool reads for a fixed number of inputs from a
# fixed seed: scenario, sweep, tune, baselines and preset files, STL and OBJ
# meshes, and G-code once app/toolpath's reader is in the tree (tests/fuzz/).
# Each kind starts from the repository's files of its kind (its seed
# corpus), copied into a folder of this run that is thrown away after it:
# the corpus does not grow between runs, and every run tries the same
# inputs in the same order (PPFC_FUZZ_SEED=0 lets libFuzzer choose).
# build-fuzz/findings/KIND/ holds what this run found (an earlier run's
# findings move to build-fuzz/findings.previous/, so a fixed crash stops
# failing); turn a finding into a regression test (test_scenario_rules.cpp's
# GarbageNeverCrashes, test_surface.cpp for meshes).
#   scripts/fuzz.sh [RUNS] [KIND...]   (default 10000 runs of every kind)
# Exit 1 when a kind found an input that crashes, hangs or leaks, or ran
# fewer than RUNS inputs within its time cap (PPFC_FUZZ_MAX_SECONDS, 900).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
runs="${1:-10000}"
shift || true
kinds=("$@")
if [ ${#kinds[@]} -eq 0 ]; then
  kinds=(scenario sweep tune baselines preset stl obj gcode)
fi

# each kind's seed files
seeds() {
  case "$1" in
    scenario) find "$root/scenarios" -name '*.yaml' ;;
    # lab_full.yaml is left out: its dry run checks the elastic joints of 8
    # trials, about 5 s of a sanitized core per input. Its keys are fuzzed
    # through the lab preset (scenarios/realism/lab.yaml, kind preset)
    sweep) find "$root/scenarios/sweeps" -name '*.yaml' ! -name lab_full.yaml ;;
    tune) find "$root/scenarios/tune" -name '*.yaml' ;;
    baselines) echo "$root/scenarios/regression/baselines.yaml" ;;
    preset) find "$root/scenarios/realism" "$root/scenarios/tuned" -name '*.yaml' ;;
    stl) find "$root/tests/fuzz/meshes" -name '*.stl' ;;
    obj) find "$root/tests/fuzz/meshes" -name '*.obj' ;;
    gcode) find "$root/scenarios/gcode" -name '*.gcode' ;;
    *) echo "fuzz: no input kind '$1' (scenario sweep tune baselines preset stl obj gcode)" >&2
      exit 2 ;;
  esac
}

targets=()
for kind in "${kinds[@]}"; do seeds "$kind" > /dev/null; targets+=("fuzz_$kind"); done
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DPPFC_FUZZ=ON -DPPFC_BUILD_TESTS=OFF > "$build.configure.log" 2>&1 || {
  cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" --target "${targets[@]}" -j "$(nproc)" > "$build.build.log" 2>&1 || {
  tail -30 "$build.build.log" >&2; exit 1; }

rm -rf "$build/findings.previous"
[ -d "$build/findings" ] && mv "$build/findings" "$build/findings.previous"
work="$(mktemp -d "${TMPDIR:-/tmp}/ppfc_fuzz_corpus.XXXXXX")"
trap 'rm -rf "$work"' EXIT
# one kind: its fuzzer on a fresh copy of its seeds; 0 when it ran every input
# and found nothing
fuzz_kind() {
  local kind="$1" log="$build/fuzz_$1.log" status=0 done_runs seconds found
  mkdir -p "$build/findings/$kind" "$work/$kind/seeds" "$work/$kind/new"
  seeds "$kind" | while read -r f; do cp "$f" "$work/$kind/seeds/"; done
  # bounded: inputs, input size, memory and time per input, time in all.
  # New inputs go to the first folder, thrown away with it
  "$build/tests/fuzz/fuzz_$kind" "$work/$kind/new" "$work/$kind/seeds" \
    -seed="${PPFC_FUZZ_SEED:-1}" -runs="$runs" -max_total_time="${PPFC_FUZZ_MAX_SECONDS:-900}" \
    -max_len=8192 -rss_limit_mb=2048 -timeout=30 -artifact_prefix="$build/findings/$kind/" \
    -print_final_stats=1 > "$log" 2>&1 || status=$?
  done_runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  seconds=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  found=$(find "$build/findings/$kind" -type f | wc -l)
  echo "fuzz: $kind: ${done_runs:-0} runs in ${seconds:-?} s, $found finding(s) (log: $log)" >&2
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    tail -25 "$log" >&2
    ls "$build/findings/$kind" >&2
    return 1
  elif [ "${done_runs:-0}" -lt "$runs" ]; then
    echo "fuzz: $kind ran ${done_runs:-0} of $runs inputs within its time cap" >&2
    return 1
  fi
}

# the kinds run side by side, one per core
failed=0
running=0
for kind in "${kinds[@]}"; do
  if [ "$running" -ge "$(nproc)" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
  fuzz_kind "$kind" &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done
exit "$failed"
