#!/usr/bin/env bash
# The sanitizer tier: a build with AddressSanitizer + UndefinedBehaviorSanitizer (CMake build type
# Asan, build-asan/) running the unit and verification tiers. Any report fails the run (UBSan halts
# on the first error; ASan's leak check is on). The golden tier stays Release (scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Asan -DSEDROCK_BUILD_BENCH=OFF > /dev/null
cmake --build build-asan -j"$(nproc)" 2>&1 | grep -E "warning:|error:" || true
cmake --build build-asan -j"$(nproc)" > /dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The two whole-chain runs of sedrock-reconstruct (Reconstruct.*, 6 minutes at sanitizer speed, both
# cores) are left to the Release tier: their stage code runs here through the single-stage app
# tests, and a sanitizer run of them was clean (docs/reliability.md).
ctest --test-dir build-asan -L "unit|verification" -E '^Reconstruct\.' --output-on-failure -j"$(nproc)" "$@"
