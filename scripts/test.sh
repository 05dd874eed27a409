#!/usr/bin/env bash
# Sets up (scripts/setup.sh), builds and runs the whole test suite with CTest.
# Usage: scripts/test.sh            Release build in build/
#        scripts/test.sh --sanitize ASan + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  # Without MPI: the MPI tests (tests/app/mpi_cli_test.cpp) run in the Release tree; under
  # LSan, Open MPI's own start-up allocations would be reported as leaks of ours.
  # -g1 (line tables: what a sanitizer's stack trace needs) instead of -g: the tree builds in
  # less time, and CI stays inside its budget.
  scripts/setup.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
    -DFIRETRACK_SANITIZE=ON -DFIRETRACK_BUILD_BENCHMARKS=OFF -DFIRETRACK_MPI=OFF -DFIRETRACK_PYTHON=OFF
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
  ctest --test-dir build-asan --output-on-failure -j 2
else
  scripts/setup.sh build
  ctest --test-dir build --output-on-failure -j 2
fi
