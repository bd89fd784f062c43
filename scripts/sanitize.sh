#!/usr/bin/env bash
# Memory-safety checks of the engine: the C++ tests built with AddressSanitizer and
# UndefinedBehaviorSanitizer (leak detection on), and the same tests under valgrind memcheck
# with zero errors and zero leaks required.  Both test runs are single-threaded, so they run
# side by side (one core each) once both builds are done.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
. scripts/ccache-env.sh
if ! command -v valgrind >/dev/null; then echo "valgrind not installed"; exit 1; fi
echo "== builds: AddressSanitizer + UndefinedBehaviorSanitizer, and Release for valgrind =="
# The sanitizer build compiles the bearing kernels for baseline x86-64 only
# (SCREWDYN_NO_CLONES), so the C++ tests also run the code path of CPUs without AVX2; the
# Release build (valgrind) and the Python tests run the x86-64-v3 clone this machine selects.
cmake -S . -B build/asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSCREWDYN_SANITIZE=ON \
      -DCMAKE_CXX_FLAGS=-DSCREWDYN_NO_CLONES -DSCREWDYN_TESTS=ON -DSCREWDYN_PYTHON=OFF >/dev/null
cmake --build build/asan -j "$jobs"
cmake -S . -B build/ctest -G Ninja -DCMAKE_BUILD_TYPE=Release -DSCREWDYN_TESTS=ON \
      -DSCREWDYN_PYTHON=OFF >/dev/null
cmake --build build/ctest -j "$jobs"

asan_log=$(mktemp)
trap 'rm -f "$asan_log"' EXIT
(
  set -e
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ./build/asan/screwdyn_tests
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1 \
    ./build/asan/screwdyn_validate >/dev/null
) >"$asan_log" 2>&1 &
asan_pid=$!

echo "== valgrind memcheck =="
set +e
valgrind --quiet --error-exitcode=3 --leak-check=full --show-leak-kinds=definite,indirect,possible \
  --errors-for-leak-kinds=definite,indirect,possible ./build/ctest/screwdyn_tests \
  --test-case-exclude="loads against a brute-force*,grouped and line-by-line loads agree on other*"
# (the two excluded cases are long loops of the same code, ~2 min under memcheck; ASan runs them)
vg_rc=$?
wait "$asan_pid"
asan_rc=$?
set -e
echo "== AddressSanitizer + UndefinedBehaviorSanitizer =="
cat "$asan_log"
if [ "$asan_rc" != 0 ]; then echo "sanitizers: FAILED (exit $asan_rc)"; exit 1; fi
echo "sanitizers: clean"
if [ "$vg_rc" != 0 ]; then echo "valgrind: FAILED (exit $vg_rc)"; exit 1; fi
echo "valgrind: 0 errors, 0 leaks"
