#!/usr/bin/env bash
# The independent check of docs/transport.md: sedrock-flow's k against OpenFOAM's simpleFoam on the
# same voxels of the chain's cemented rock (a 0.25 mm cube at the centre of the golden layer, along
# z, between reservoirs), at the image's resolution and with every voxel split in 2^3 (and, asked
# for, 4^3: REFINES="1 2 4"; the table lists every resolution found in OUT).
#   bash scripts/transport-openfoam-check.sh IMAGE [OUT=out/openfoam-check] [NP=2] [REFINES="1 2"]
# IMAGE: 3-cement/labels.tif of `sedrock-reconstruct --out DIR`. Needs Debian's openfoam
# (scripts/install-deps.sh --studies). About 15 minutes on 2 cores for "1 2"; 4^3 adds about half
# an hour and 10 GB (simpleFoam meshes 8 million cells before it subsets them).
set -euo pipefail
cd "$(dirname "$0")/.."
image=${1:?usage: transport-openfoam-check.sh IMAGE [OUT] [NP]}
out=${2:-out/openfoam-check}
np=${3:-2}
refines=${4:-1 2}
region="0.002375 0.002625 0.002375 0.002625 0.002375 0.002625"
mkdir -p "$out"
# OpenFOAM's bashrc reads the caller's arguments as its own: source it with none.
set +u --
# shellcheck disable=SC1091
. /usr/share/openfoam/etc/bashrc 2> /dev/null || true
set -u
for refine in $refines; do
  d="$out/refine$refine"
  rm -rf "$d"
  build/apps/flow/sedrock-flow --image "$image" --region $region --axis z --refine "$refine" --threads "$np" \
    --out "$d/sedrock" --export-openfoam "$d/openfoam" 2> "$d.sedrock.log"
  start=$(date +%s)
  "$d/openfoam/Allrun" "$np" > "$d.openfoam.json"
  echo "$(( $(date +%s) - start ))" > "$d.openfoam.seconds"
done
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
print("| voxels | sedrock k (m²) | simpleFoam k (m²) | sedrock / simpleFoam − 1 | sedrock steps, s | simpleFoam iterations, s | Re |")
print("|---|---|---|---|---|---|---|")
import os
for r in (1, 2, 3, 4, 5, 6, 8):
    if not os.path.exists(f"{out}/refine{r}.openfoam.json"): continue
    s = json.load(open(f"{out}/refine{r}/sedrock/summary.json"))
    f = json.load(open(f"{out}/refine{r}.openfoam.json"))
    secs = open(f"{out}/refine{r}.openfoam.seconds").read().strip()
    ks, kf = s["permeability_m2"]["z"], f["permeability_m2"]
    d = s["dims"]
    print(f"| {d[0]}x{d[1]}x{d[2]} ({s['voxel_size_m']*1e6:.2f} um) | {ks:.4e} | {kf:.4e} | {ks/kf-1:+.2%} | "
          f"{s['iterations']['flow']['z']}, {s['wall_seconds']:.0f} | {f['iterations']}{'' if f['converged'] else ' (not converged)'}, {secs} | {f['reynolds_number']:.1e} |")
PY
