#!/usr/bin/env bash
# Build and run every test tier (unit, verification, golden) with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
