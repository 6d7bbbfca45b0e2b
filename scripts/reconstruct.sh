#!/usr/bin/env bash
# The main job, as earlier versions ran it: now one run of sedrock-reconstruct on its built-in
# default (the paper's Fontainebleau case; README). Kept for scripts that call it.
#   bash scripts/reconstruct.sh [OUT=out] [THREADS=2] [GRAINS=14000]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
threads=${2:-2}
grains=${3:-14000}
exec build/apps/reconstruct/sedrock-reconstruct --out "$out" --threads "$threads" --grains "$grains"
