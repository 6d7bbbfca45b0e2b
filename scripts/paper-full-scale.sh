#!/usr/bin/env bash
# The full-scale Fig. 4 / Fig. 5 runs and their sensitivity checks (docs/depositional-results.md).
#   bash scripts/paper-full-scale.sh [OUT=out/full] [THREADS=1]
# Runs: fig4 (14,000 grains), fig5 wall compaction and vertical shift from it; the same with the
# strain rate halved; with Kn ten times stiffer (dt / sqrt(10)); sedimentation with Kn x 10 and
# with alpha = 100 1/s. Prints one line per run from its summary.json.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/full}
threads=${2:-1}
bin=build/apps
cfg=configs/paper
mkdir -p "$out"
stiff="$out/stiff.toml"
printf '[material]\nkn_N_m = 1000.0\nkt_N_m = 660.0\n[solver]\ndt_s = 3.16e-7\n' > "$stiff"
water="$out/water.toml"
printf '[material]\nalpha_per_s = 100.0\n' > "$water"
run() { echo "+ $*" >&2; "$@" 2>&1 | grep -vE '^\[(settle|compact)\]' >&2 || true; }

run $bin/sediment/sedrock-sediment --config $cfg/fig4-sedimentation.toml --threads "$threads" --out "$out/fig4"
run $bin/compact/sedrock-compact --pack "$out/fig4/pack.csv" --config $cfg/fig5-compaction.toml --threads "$threads" --out "$out/fig5"
run $bin/compact/sedrock-compact --pack "$out/fig4/pack.csv" --config $cfg/fig5-compaction.toml --method shift --out "$out/fig5-shift"
run $bin/compact/sedrock-compact --pack "$out/fig4/pack.csv" --config $cfg/fig5-compaction.toml --rate 1.0 --threads "$threads" --out "$out/fig5-half-rate"
sed -e 's/^kn_N_m = 100.0/kn_N_m = 1000.0/' -e 's/^kt_N_m = 66.0/kt_N_m = 660.0/' -e 's/^dt_s = 1.0e-6.*/dt_s = 3.16e-7/' \
  $cfg/fig5-compaction.toml > "$out/fig5-stiff.toml"
run $bin/compact/sedrock-compact --pack "$out/fig4/pack.csv" --config "$out/fig5-stiff.toml" --threads "$threads" --out "$out/fig5-stiff"
sed -e 's/^kn_N_m = 100.0.*/kn_N_m = 1000.0/' -e 's/^kt_N_m = 66.0.*/kt_N_m = 660.0/' -e 's/^dt_s = 1.0e-6.*/dt_s = 3.16e-7/' \
  $cfg/fig4-sedimentation.toml > "$out/fig4-stiff.toml"
run $bin/sediment/sedrock-sediment --config "$out/fig4-stiff.toml" --threads "$threads" --out "$out/fig4-stiff"
sed -e 's/^alpha_per_s = 10.0.*/alpha_per_s = 100.0/' $cfg/fig4-sedimentation.toml > "$out/fig4-water.toml"
run $bin/sediment/sedrock-sediment --config "$out/fig4-water.toml" --threads "$threads" --out "$out/fig4-water"
rm -f "$stiff" "$water"

for d in fig4 fig4-stiff fig4-water fig5 fig5-shift fig5-half-rate fig5-stiff; do
  /usr/bin/python3 - "$out/$d/summary.json" "$d" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
keys = ["pack_height_m", "porosity_region", "porosity_layer", "porosity_whole", "overlap_volume_fraction",
        "wall_stress_pa", "inertial_number", "steps", "wall_seconds", "max_overlap_over_rmin", "coordination_number"]
print(sys.argv[2] + ": " + ", ".join(f"{k}={s[k]:.4g}" for k in keys if k in s and s[k] is not None))
PY
done
