#!/usr/bin/env bash
# Builds the scenario loader's libFuzzer target with clang (ASan + UBSan) in
# build-fuzz/ and runs it for a bounded time on a corpus seeded from
# scenarios/ (the corpus grows in build-fuzz/corpus and is kept between runs).
# A crash leaves its input in build-fuzz/findings/; turn it into a regression
# test in tests/app/test_scenario_rules.cpp (GarbageNeverCrashes).
#   scripts/fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build-fuzz"
seconds="${1:-60}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DPPFC_FUZZ=ON -DPPFC_BUILD_TESTS=OFF > "$build.configure.log" 2>&1 || {
  cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build" --target fuzz_scenario -j "$(nproc)" > "$build.build.log" 2>&1 || {
  tail -30 "$build.build.log" >&2; exit 1; }
mkdir -p "$build/corpus" "$build/findings"
find "$root/scenarios" -name '*.yaml' -exec cp {} "$build/corpus/" \;
# bounded: time, input size, memory per input, time per input.
# a fixed seed: the same inputs in the same order on every run (CI), up to
# where the time limit cuts; PPFC_FUZZ_SEED=0 lets libFuzzer choose
"$build/tests/fuzz/fuzz_scenario" "$build/corpus" -seed="${PPFC_FUZZ_SEED:-1}" \
  -max_total_time="$seconds" -max_len=8192 \
  -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$build/findings/" -print_final_stats=1 \
  2>&1 | tail -25
