#!/usr/bin/env bash
# The reconstructed rock's own triaxial test under different cement: placement (zeta = 1 against
# zeta = -1 at the same final porosity of 18%) and amount (zeta = 1 at 18% against 12%), all on ONE
# compacted pack (the first run's stages 1-2 are copied into the others, which then --resume from
# their cement stage). Prints a table from the runs' summary.json (docs/reconstructed-rock.md).
#   bash scripts/rock-cement-placement.sh [OUT=out/rock] [GRAINS=14000]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/rock}
grains=${2:-14000}
bin=build/apps/reconstruct/sedrock-reconstruct
mkdir -p "$out"
variant() {  # variant NAME ZETA TARGET: a config in OUT/NAME.toml
  cat > "$out/$1.toml" <<TOML
# written by scripts/rock-cement-placement.sh
seed = 1
test = "triaxial"
[solver]
threads = 2
[diagenesis]
xi = 1.0
zeta = $2
target_porosity = $3
region = "layer"
TOML
}
variant zeta1-18 1.0 0.18
variant zeta-1-18 -1.0 0.18
variant zeta1-12 1.0 0.12
variant zeta-1-12 -1.0 0.12
first=zeta1-18
if [ ! -f "$out/$first/summary.json" ]; then
  if [ -f "$out/$first/run.json" ]; then $bin --out "$out/$first" --resume
  else $bin --config "$out/$first.toml" --grains "$grains" --out "$out/$first"; fi
fi
for v in zeta-1-18 zeta1-12 zeta-1-12; do
  [ -f "$out/$v/summary.json" ] && continue
  if [ ! -f "$out/$v/run.json" ]; then
    mkdir -p "$out/$v"
    cp -r "$out/$first/1-sediment" "$out/$first/2-compact" "$out/$v/"
    python3 - "$out/$first/run.json" "$out/$v.toml" "$out/$v/run.json" <<'PY'
import json, sys
rec = json.load(open(sys.argv[1]))
rec["config_file"] = sys.argv[2]
rec["config_text"] = open(sys.argv[2]).read()
json.dump(rec, open(sys.argv[3], "w"), indent=2)
PY
  fi
  $bin --out "$out/$v" --resume
done
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
print("| run | zeta | porosity | kappa | bonds/grain | mean neck radius (um) | cement share of bond area | E (GPa) | nu | peak sigma1 (MPa) | strain at peak | broken at peak |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for v in ["zeta1-18", "zeta-1-18", "zeta1-12", "zeta-1-12"]:
    p = os.path.join(out, v, "summary.json")
    if not os.path.exists(p):
        continue
    s = json.load(open(p)); t = json.load(open(os.path.join(out, v, "5-triaxial", "summary.json"))); g = t["specimen"]
    print(f"| {v} | {s['zeta']:g} | {s['porosity_final']:.3f} | {s['kappa']:.3g} | {g['bonds_per_grain']:.2f} | "
          f"{g['mean_bond_radius_m'] * 1e6:.1f} | {g['cement_fraction_of_bond_area']:.2f} | {t['youngs_modulus_pa'] / 1e9:.2f} | "
          f"{t['poisson_ratio']:.3f} | {t['peak_stress_pa'] / 1e6:.1f} | {100 * t['strain_at_peak']:.3f}% | "
          f"{100 * t['broken_fraction_at_peak']:.1f}% |")
PY
