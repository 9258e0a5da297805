#!/usr/bin/env bash
# The main job: installs what is missing, builds Release, runs the nominal
# scenario (the paper's set-up) into runs/nominal (or the folder given),
# renders it off-screen and plots it.
#   scripts/run.sh [OUT_DIR] [ppfc-sim run options, e.g. --set seed=2]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PPFC_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
out="${1:-$root/runs/nominal}"
shift || true
status=0
"$build/app/ppfc-sim" run "$root/scenarios/nominal.yaml" --out "$out" --render "$@" || status=$?
/usr/bin/python3 "$root/scripts/plot_run.py" "$out"
exit $status
