#!/usr/bin/env bash
# The main job: installs what is missing, builds Release, and runs the
# nominal scenario. Until the testbed lands it runs the controller benchmark.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PPFC_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
out="${1:-$root/runs/bench}"
mkdir -p "$out"
"$build/tests/bench/ppfc-bench" --json "$out/bench.json" --dump "$out/instances.jsonl"
echo "results in $out"
