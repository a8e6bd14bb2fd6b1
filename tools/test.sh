#!/usr/bin/env bash
# Sets up (tools/setup.sh), then runs the whole test suite on the optimised
# build, and every test not labelled `long` (the column and sweep runs, which
# would take a quarter of an hour under the sanitizers on two cores, and the
# 1e5-step energy drift; the other core, io, fits and mission tests all run)
# again on a build with AddressSanitizer and UndefinedBehaviorSanitizer
# (build/asan). Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh

jobs=$(nproc)
# ctest runs $jobs tests at once: one OpenMP thread each, and threads that sleep
# instead of spinning when idle. Two spinning teams per core made the column
# tests 15 to 20 times slower. (Tests of threading set their own counts.)
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
echo "== tests: release build (set-up and build took ${SECONDS} s)"
ctest --test-dir build/release --output-on-failure -j"$jobs"

echo "== tests: ASan + UBSan build (${SECONDS} s so far)"
# -O1 -g1 without NDEBUG: asserts on, line numbers in reports, a quick compile.
# A unity build (every target's files compiled in batches): instrumented code
# of the header-only libraries is compiled once per batch, not once per file.
cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DREGOSEIS_SANITIZE=ON -DREGOSEIS_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON
# Only what that run executes (target quick_tests): the long tests' executables
# are not built here, and their placeholders (NAME_NOT_BUILT) are skipped.
cmake --build build/asan -j"$jobs" --target quick_tests
# halt_on_error: a sanitizer report fails the test that caused it.
ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1 \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir build/asan --output-on-failure -j"$jobs" --timeout 900 --label-exclude long --exclude-regex '_NOT_BUILT$'
echo "== all tests passed (${SECONDS} s in all)"
