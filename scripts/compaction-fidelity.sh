#!/usr/bin/env bash
# The compaction-fidelity runs of docs/depositional-results.md (full scale, 14,000 grains): one
# Fig. 4 sedimentation, then from that pack the wall compaction by 18.8% under each H0 rule
# (half_density, the default; top; seated), the default with frictionless side walls only, and the
# vertical shift. Prints one line per run from its summary.json.
#   bash scripts/compaction-fidelity.sh [OUT=out/fidelity] [THREADS=2] [SEED=1]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/fidelity}
threads=${2:-2}
seed=${3:-1}
bin=build/apps
cfg=configs/paper/fig5-compaction.toml
mkdir -p "$out"
run() { echo "+ $*" >&2; "$@" 2>&1 | grep -vE '^\[(settle|compact)\]' >&2 || true; }
[ -f "$out/fig4/pack.csv" ] ||
  run $bin/sediment/sedrock-sediment --config configs/paper/fig4-sedimentation.toml --seed "$seed" --threads "$threads" --out "$out/fig4"
for rule in half_density top seated; do
  cat "$cfg" | sed "s/^\[compact\]/[compact]\nh0_rule = \"$rule\"/" > "$out/rule-$rule.toml"
  run $bin/compact/sedrock-compact --pack "$out/fig4/pack.csv" --config "$out/rule-$rule.toml" --threads "$threads" --out "$out/wall-$rule"
done
sed "s/^\[compact\]/[compact]\nside_wall_friction = 0.0/" "$cfg" > "$out/frictionless-sides.toml"
run $bin/compact/sedrock-compact --pack "$out/fig4/pack.csv" --config "$out/frictionless-sides.toml" --threads "$threads" --out "$out/wall-frictionless-sides"
run $bin/compact/sedrock-compact --pack "$out/fig4/pack.csv" --config "$cfg" --method shift --out "$out/shift"
for d in fig4 wall-half_density wall-top wall-seated wall-frictionless-sides shift; do
  /usr/bin/python3 - "$out/$d/summary.json" "$d" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
keys = ["pack_height_m", "pack_surface_height_m", "h0_m", "h0_top_m", "h0_half_density_m", "seated_step",
        "porosity_region", "porosity_layer", "porosity_whole", "tracked_strain_layer", "tracked_strain_whole",
        "overlap_volume_fraction", "wall_stress_pa", "steps", "wall_seconds"]
print(sys.argv[2] + ": " + ", ".join(f"{k}={s[k]:.4g}" for k in keys if k in s and s[k] is not None))
PY
done
