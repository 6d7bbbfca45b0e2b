#!/usr/bin/env bash
# Runs the voxel benchmark cases at 1 and 2 threads, with and without cement; one JSON line each.
# usage: bench/voxel/run.sh [BUILD_DIR=build] [CASES="paper whole"]
set -eu
build=${1:-build}
cases=${2:-paper whole}
for c in $cases; do
  for cement in 0 1; do
    for t in 1 2; do
      "$build/bench/voxel/bench_voxel" "$c" "$t" "$cement"
    done
  done
done
