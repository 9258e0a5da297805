#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds Release, checks the
# formatting of every C++ file and runs ctest (unit tests, closed loops, the
# regression gate, kill-and-resume, the include layers);
# then the unit tests and the closed-loop tests again in an AddressSanitizer +
# UndefinedBehaviorSanitizer build (build-asan/), and a fuzzer of every input
# kind for a fixed number of runs (build-fuzz/, scripts/fuzz.sh). PPFC_QUICK=1
# skips the last two.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PPFC_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
# every C++ file as .clang-format has it
find "$root/app" "$root/controller" "$root/tests" "$root/examples" \
  \( -name '*.cpp' -o -name '*.hpp' \) -print0 |
  xargs -0 clang-format --dry-run -Werror || {
  echo "test: files differ from .clang-format (clang-format -i them)" >&2; exit 1; }
(cd "$build" && ctest --output-on-failure -j "$(nproc)" --timeout 1500)
# the SLURM test's lines (job ids, array, dependency, comparison, times): ctest
# shows a passing test's output only with -V
if [ -s "$build/slurm_cluster.txt" ]; then sed 's/^/test: /' "$build/slurm_cluster.txt" >&2; fi
[ "${PPFC_QUICK:-0}" = 1 ] && exit 0

echo "test: sanitizer build (build-asan)" >&2
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPPFC_SANITIZE=ON > /dev/null
cmake --build "$root/build-asan" -j "$(nproc)" > "$root/build-asan.log" 2>&1 || {
  tail -40 "$root/build-asan.log" >&2; exit 1; }
# the benchmarks' reference solvers (IPOPT's Fortran runtime) are not ours to sanitize; the
# installed tree is packaging, checked in the Release pass (an outside program built without the
# sanitizers cannot link the sanitized library)
(cd "$root/build-asan" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0" \
  ctest --output-on-failure -j "$(nproc)" --timeout 1500 -E "SolverReference|regression_gate|install_tree")

echo "test: fuzzing every input kind, ${PPFC_FUZZ_RUNS:-10000} runs each (build-fuzz)" >&2
"$root/scripts/fuzz.sh" "${PPFC_FUZZ_RUNS:-10000}" || {
  echo "test: the fuzzers found inputs that crash, hang or leak (build-fuzz/findings/)," \
    "or ran short" >&2
  exit 1
}
