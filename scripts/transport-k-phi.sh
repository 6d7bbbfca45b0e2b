#!/usr/bin/env bash
# The k–φ study of docs/transport.md: the permeability and formation factor of the main job's rock
# along the chain — after sedimentation, after wall compaction by 5, 10 and 18.8% (0% is the settled
# pack), and after Eq. 16 cement at final porosities of 10, 14, 18 and 22% (ζ = 1) and at 18% with
# ζ = 0 and −1 — each on the central 1 × 1 × 0.6 mm column of the golden layer (FLOW1's), along z,
# between reservoirs; then the k–φ plot over the Fontainebleau trend of Bourbié & Zinszner (1985),
# k = 0.303 φ^3.05 mD (φ in %).
#   bash scripts/transport-k-phi.sh CHAIN [OUT=out/k-phi] [THREADS=2]
# CHAIN: the folder of `sedrock-reconstruct --out CHAIN` (the built-in default, 14,000 grains).
# About 40 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
chain=${1:?usage: transport-k-phi.sh CHAIN [OUT] [THREADS]}
out=${2:-out/k-phi}
threads=${3:-2}
bin=build/apps
mkdir -p "$out"
region="0.0020 0.0030 0.0020 0.0030 0.0022 0.0028"
region_csv="0.0020,0.0030,0.0020,0.0030,0.0022,0.0028"
flow() {  # flow NAME ARGS...: sedrock-flow on a pack or image, z only, into OUT/flow/NAME
  local name=$1
  shift
  mkdir -p "$out/flow"
  if [ ! -f "$out/flow/$name/summary.json" ]; then
    "$bin/flow/sedrock-flow" "$@" --region $region --axis z --threads "$threads" --out "$out/flow/$name" \
      2> "$out/flow/$name.log"
  fi
  echo "$name|sedrock-flow $*" >> "$out/commands.txt"
}
: > "$out/commands.txt"
flow sediment --pack "$chain/1-sediment/pack.csv" --voxel 5e-6
for r in 0.05 0.10; do
  if [ ! -f "$out/compact-$r/pack.csv" ] || [ ! -f "$out/compact-$r/summary.json" ]; then
    "$bin/compact/sedrock-compact" --pack "$chain/1-sediment/pack.csv" --reduction "$r" --threads "$threads" \
      --out "$out/compact-$r" 2> "$out/compact-$r.log"
  fi
  flow "compact-$r" --pack "$out/compact-$r/pack.csv" --voxel 5e-6
done
flow compact-0.188 --pack "$chain/2-compact/pack.csv" --voxel 5e-6
for cement in "1 0.10" "1 0.14" "1 0.18" "1 0.22" "0 0.18" "-1 0.18"; do
  set -- $cement
  name="cement-zeta$1-phi$2"
  if [ ! -f "$out/$name/labels.tif" ] || [ ! -f "$out/$name/summary.json" ]; then
    "$bin/diagenesis/sedrock-diagenesis" --pack "$chain/2-compact/pack.csv" --region "$region_csv" --xi 1 --zeta "$1" \
      --target-porosity "$2" --threads "$threads" --out "$out/$name" 2> "$out/$name.diag.log"
  fi
  flow "$name" --image "$out/$name/labels.tif"
done
# Debian's python3 (its python3-matplotlib), not another python3 first on PATH.
"$( [ -x /usr/bin/python3 ] && echo /usr/bin/python3 || echo python3)" scripts/k_phi_plot.py "$out"
