#!/usr/bin/env bash
# The main job: the paper's full reconstruction on its built-in default (Fontainebleau case).
#   bash scripts/reconstruct.sh [OUT=out] [THREADS=2] [GRAINS=14000]
# 1. sedimentation of 14,000 grains, R ~ U[0.07, 0.13] mm, 5 x 5 x 6 mm box (Fig. 4)
# 2. uniaxial wall compaction by 18.8% bulk volume reduction (Fig. 5)
# 3. quartz cement, Eq. 16 with xi = 1, zeta = 1, kappa = 0.435 (Fig. 9), in the golden layer
#    (z in [2.2, 2.8] mm, 0.5 mm inside the side walls) at 5 um, and in the paper's region
# Each stage writes summary.json, pack.csv / images into OUT/<stage>; a summary line per stage
# is printed at the end. About 5 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
threads=${2:-2}
grains=${3:-14000}
bin=build/apps
py=/usr/bin/python3
mkdir -p "$out"
$bin/sediment/sedrock-sediment --config configs/paper/fig4-sedimentation.toml --grains "$grains" \
  --threads "$threads" --out "$out/1-sediment"
$bin/compact/sedrock-compact --pack "$out/1-sediment/pack.csv" --config configs/paper/fig5-compaction.toml \
  --threads "$threads" --out "$out/2-compact"
region() { $py -c "import json,sys; print(','.join(repr(v) for v in json.load(open(sys.argv[1]))[sys.argv[2]]))" "$1" "$2"; }
layer=$(region "$out/2-compact/summary.json" layer_m)
paper=$(region "$out/2-compact/summary.json" region_m)
$bin/diagenesis/sedrock-diagenesis --pack "$out/2-compact/pack.csv" --region "$layer" --voxel 5e-6 \
  --xi 1 --zeta 1 --kappa 0.435 --seed 1 --out "$out/3-cement-layer"
$bin/diagenesis/sedrock-diagenesis --pack "$out/2-compact/pack.csv" --region "$paper" --voxel 5e-6 \
  --xi 1 --zeta 1 --kappa 0.435 --seed 1 --out "$out/3-cement-region"
$py - "$out" <<'PY'
import json, sys
o = sys.argv[1]
s = json.load(open(f"{o}/1-sediment/summary.json"))
print(f"sedimentation: pack height {s['pack_height_m']*1e3:.3f} mm (paper 4.63), porosity layer {s['porosity_layer']:.3f}, region {s['porosity_region']:.3f} (paper 0.40)")
c = json.load(open(f"{o}/2-compact/summary.json"))
print(f"compaction:    reduction {c['bulk_volume_reduction']:.3f}, porosity layer {c['porosity_layer']:.3f}, region {c['porosity_region']:.3f} (paper 0.287)")
for k in ("layer", "region"):
    d = json.load(open(f"{o}/3-cement-{k}/summary.json"))
    print(f"cementation ({k}): porosity {d['porosity_before']:.3f} -> {d['porosity_after']:.3f} (paper 0.287 -> 0.180), kappa {d['kappa']}")
PY
