#!/usr/bin/env bash
# ppfc-sim merge refuses a folder that is not a sweep's with exit code 2 and
# a message naming it, and writes nothing.
#   tests/scripts/merge_exit_code.sh PPFC_SIM WORK_DIR
set -uo pipefail
sim="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work/empty"
"$sim" merge "$work/empty" --out "$work/merged" 2> "$work/stderr"
code=$?
message=$(cat "$work/stderr")
if [ "$code" -ne 2 ]; then
  echo "FAIL: exit code $code, expected 2 ($message)" >&2; exit 1
fi
if [ "$message" != "ppfc-sim: merge: $work/empty is not a sweep folder: it has no trials.csv" ]; then
  echo "FAIL: the message was: $message" >&2; exit 1
fi
if [ -e "$work/merged" ]; then
  echo "FAIL: $work/merged was written" >&2; exit 1
fi
echo "exit code 2: $message"
rm -rf "$work"
