#!/usr/bin/env bash
# Runs a notebook as a user opens and runs it: every cell in order, in a fresh kernel, with
# Debian's jupyter-nbconvert (python3 -m nbconvert --execute); the executed copy goes to OUT.
# Fails when a cell raises.
#   run_notebook.sh PYTHON NOTEBOOK.ipynb OUT_DIR
set -euo pipefail
python="$1" notebook="$2" out="$3"
mkdir -p "$out"
cd "$out"
"$python" -m nbconvert --to notebook --execute --ExecutePreprocessor.timeout=600 \
  --ExecutePreprocessor.kernel_name=python3 --output-dir "$out" "$notebook"
echo "run_notebook: every cell of $(basename "$notebook") ran; the executed copy is in $out"
