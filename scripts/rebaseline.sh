#!/usr/bin/env bash
# Rewrites the regression gate's baselines on purpose: runs the gate, shows
# the table, and only with --yes replaces scenarios/regression/baselines.yaml
# with this run's values (then shows the diff to commit with a reason).
#   scripts/rebaseline.sh          # dry run: what would change
#   scripts/rebaseline.sh --yes    # rewrite
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PPFC_BUILD_DIR:-$root/build}"
baselines="$root/scenarios/regression/baselines.yaml"
"$root/scripts/setup.sh" > /dev/null
if [ "${1:-}" != "--yes" ]; then
  "$build/app/ppfc-sim" check "$baselines" || true
  echo "rebaseline: nothing written; run with --yes to replace $baselines with these values" >&2
  exit 0
fi
"$build/app/ppfc-sim" check "$baselines" --rewrite
git -C "$root" --no-pager diff --stat -- "$baselines" || true
echo "rebaseline: $baselines rewritten; commit it with the reason for the change" >&2
