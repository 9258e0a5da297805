#!/usr/bin/env bash
# The installed tree (README, "Install"): cmake --install into a fresh prefix;
# the installed ppfc-sim, run from /, on the installed short scenario (whose
# ../scenes and ../assets must resolve inside the prefix) and finding its data
# there; then examples/drive_controller configured and built against the
# installed package alone (find_package(ppfc)) and run on the installed URDF.
#
#   install_tree.sh CMAKE BUILD_DIR SOURCE_DIR LIBDIR CXX
#
# Writes only under a fresh mktemp folder, removed at the end.
set -euo pipefail
cmake="$1" build="$2" source="$3" libdir="$4" cxx="$5"
work="$(mktemp -d "${TMPDIR:-/tmp}/ppfc_install_tree.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "install_tree: $*" >&2; exit 1; }

# 1. the install, and what lands where
"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log" ||
  fail "cmake --install $build failed: $(tail -5 "$work/install.log")"
prefix="$(cd "$work/prefix" && pwd -P)"  # as /proc/self/exe will name it
share="$prefix/share/ppfc"
for f in bin/ppfc-sim share/ppfc/scenarios/short.yaml share/ppfc/scenes/panda_printhead.xml \
  share/ppfc/assets/panda/panda_printhead.urdf share/ppfc/scenarios/regression/baselines.yaml \
  share/ppfc/scenarios/tuned/plus.yaml share/ppfc/scripts/plot_run.py \
  include/ppfc/path_following_controller.hpp "$libdir/libppfc_controller.a" \
  "$libdir/cmake/ppfc/ppfcConfig.cmake" "$libdir/cmake/ppfc/ppfcConfigVersion.cmake" \
  "$libdir/cmake/ppfc/ppfcTargets.cmake"; do
  [ -e "$prefix/$f" ] || fail "expected $prefix/$f after cmake --install, found no such file"
done
# no tests, no benchmarks, no testbed libraries
[ "$(ls "$prefix/bin")" = ppfc-sim ] || fail "expected only ppfc-sim in bin/, found: $(ls "$prefix/bin")"
libs="$(cd "$prefix/$libdir" && find . -path './python3*' -prune -o \( -name '*.a' -o -name '*.so*' \) \
  -print | sort | tr '\n' ' ')"
[ "$libs" = "./libppfc_controller.a " ] || fail "expected only libppfc_controller.a, found: $libs"

# 2. the installed binary, from /, on the installed scenario
(cd / && env -u PPFC_DATA_DIR "$prefix/bin/ppfc-sim" run "$share/scenarios/short.yaml" \
  --out "$work/run") > "$work/run.txt" 2> "$work/run.err" ||
  fail "the installed ppfc-sim run failed ($?): $(cat "$work/run.txt" "$work/run.err")"
grep -q "^short: completed," "$work/run.txt" ||
  fail "expected 'short: completed,' from the installed run, found: $(cat "$work/run.txt")"
[ -s "$work/run/metrics.json" ] || fail "expected $work/run/metrics.json, found none"
sed 's/^/install_tree: run from \/: /' "$work/run.txt"
# the Python package (python/, built when pybind11-dev is there), found under the prefix by
# Debian's python3 and giving the installed ppfc-sim's run
site="$(find "$prefix/lib" -maxdepth 2 -path '*/python3*/*-packages' | head -1)"
if [ -n "$site" ]; then
  (cd / && PYTHONPATH="$site" /usr/bin/python3 -c "
import json, ppfc, sys
run = ppfc.run('$share/scenarios/short.yaml')
cli = json.load(open('$work/run/metrics.json'))
assert ppfc.__file__.startswith('$site'), ppfc.__file__
assert run.metrics['tracking_rms_mm'] == cli['tracking_rms_mm'], (run.metrics, cli)
print('install_tree: python from %s: %r' % ('$site', run))") ||
    fail "the installed Python package failed on the installed short.yaml"
fi
# its data folder is the prefix's share/ppfc, PPFC_DATA_DIR before it
help="$(cd / && env -u PPFC_DATA_DIR "$prefix/bin/ppfc-sim" --help)"
grep -qxF "Data folder (scenes, assets, scenarios, scripts): $share" <<< "$help" ||
  fail "expected the data folder $share in --help, found: $(tail -2 <<< "$help")"
help="$(cd / && PPFC_DATA_DIR="$source" "$prefix/bin/ppfc-sim" --help)"
grep -qxF "Data folder (scenes, assets, scenarios, scripts): $source" <<< "$help" ||
  fail "expected PPFC_DATA_DIR's $source in --help, found: $(tail -2 <<< "$help")"
# a PPFC_DATA_DIR that names no folder is bad input, refused before any run
code=0
(cd / && PPFC_DATA_DIR="$work/none" "$prefix/bin/ppfc-sim" check) > /dev/null 2> "$work/check.err" ||
  code=$?
[ "$code" = 2 ] || fail "expected exit 2 for PPFC_DATA_DIR=$work/none, found $code"
grep -qF "PPFC_DATA_DIR: expected a folder" "$work/check.err" ||
  fail "expected PPFC_DATA_DIR's error, found: $(cat "$work/check.err")"

# 3. an outside program on the installed package
"$cmake" -S "$source/examples/drive_controller" -B "$work/example" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" > "$work/example.log" 2>&1 ||
  fail "configuring examples/drive_controller failed: $(tail -20 "$work/example.log")"
grep -qxF "ppfc_DIR:PATH=$prefix/$libdir/cmake/ppfc" "$work/example/CMakeCache.txt" ||
  fail "expected find_package(ppfc) to find $prefix/$libdir/cmake/ppfc, found: $(grep ppfc_DIR "$work/example/CMakeCache.txt")"
"$cmake" --build "$work/example" -j 2 >> "$work/example.log" 2>&1 ||
  fail "building examples/drive_controller failed: $(tail -20 "$work/example.log")"
"$work/example/drive_controller" "$share/assets/panda/panda_printhead.urdf" > "$work/drive.txt" ||
  fail "drive_controller exited $?: $(cat "$work/drive.txt")"
sed 's/^/install_tree: drive_controller: /' "$work/drive.txt"
