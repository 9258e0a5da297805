#!/usr/bin/env bash
# The main job: installs what is missing, builds Release and runs the nominal
# scenario (the paper's set-up) into runs/nominal, or into the folder given.
#   scripts/run.sh [OUT_DIR] [ppfc-sim run options, e.g. --set seed=2]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PPFC_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
out="${1:-$root/runs/nominal}"
shift || true
"$build/app/ppfc-sim" run "$root/scenarios/nominal.yaml" --out "$out" "$@"
