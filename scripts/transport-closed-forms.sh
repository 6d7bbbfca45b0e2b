#!/usr/bin/env bash
# The closed-form study of docs/transport.md: sedrock's permeability and formation factor of the
# plane slit, the square duct and Zick & Homsy's simple cubic sphere arrays (and Maxwell's F for
# the dilute one) against the resolution, as CSV on stdout and in OUT/closed-forms.csv.
#   bash scripts/transport-closed-forms.sh [OUT=out/transport-closed-forms] [THREADS=2]
# About an hour on 2 cores (the dilute arrays at a = 20 voxels and the dense ones at a = 40 dominate).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/transport-closed-forms}
threads=${2:-2}
study=build/tests/voxel/voxel_transport_study
[ -x "$study" ] || { echo "build first: bash scripts/build.sh" >&2; exit 2; }
mkdir -p "$out"
{
  "$study" slit 4 8 16 32 --threads "$threads"
  "$study" duct 6 12 24 48 --threads "$threads" | tail -n +2
  # Cells of n voxels: the sphere radius a = n (3c/4π)^(1/3) is about 8, 12, 16, 20 voxels, and
  # 30 and 40 for the denser arrays, whose narrow throats converge later.
  # tau 3 converges the open (dilute) arrays five times faster than tau 1, to the same k (the
  # study passes tau+ as given; sedrock-flow's default rule gives these cells 3 as well).
  "$study" spheres 0.027 43 64 86 107 --threads "$threads" --tau 3 | tail -n +2
  "$study" spheres 0.064 32 48 64 80 --threads "$threads" --tau 3 | tail -n +2
  "$study" spheres 0.125 26 39 52 64 96 --threads "$threads" --tau 1.5 | tail -n +2
  "$study" spheres 0.216 21 32 43 54 81 --threads "$threads" --tau 1.5 | tail -n +2
  "$study" spheres 0.343 18 28 37 46 69 92 --threads "$threads" | tail -n +2
  "$study" spheres 0.45 17 25 34 42 63 84 --threads "$threads" | tail -n +2
  "$study" spheres 0.5236 16 24 32 40 60 80 --threads "$threads" | tail -n +2
  # The relaxation time at fixed geometry (c = 0.216, a = 12).
  "$study" tau 0.216 32 0.6 0.8 1.0 1.5 2.0 3.0 --threads "$threads" | tail -n +2
} | tee "$out/closed-forms.csv"
