#!/usr/bin/env bash
# Run every test: the C++ unit tests and validation report (CTest), then pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build/ctest -G Ninja -DCMAKE_BUILD_TYPE=Release -DSCREWDYN_TESTS=ON -DSCREWDYN_PYTHON=OFF >/dev/null
cmake --build build/ctest -j "$jobs"
ctest --test-dir build/ctest --output-on-failure
# pytest runs against the installed package (scripts/install-deps.sh); exit code 5 means
# "no tests collected", which is a failure for us too.
set +e
python3 -m pytest -q "$@"
rc=$?
set -e
if [ "$rc" = "5" ]; then echo "pytest collected no tests"; exit 1; fi
exit "$rc"
