#!/usr/bin/env bash
# The CI-scale compression test over several realizations (seeds) of its specimen: how much the
# golden test's figures scatter from specimen to specimen (docs/compression-test.md). Each seed is
# one sedrock-biaxial run of the paper's config at --scale SCALE and --rate 2 (the golden test's),
# kept in OUT/seedN/ (a complete run is not repeated); then a Markdown table of the figures the
# golden test asserts, with their ranges.
#   bash scripts/biaxial-realizations.sh [OUT=out/realizations] [SCALE=0.5] [SEEDS="1 2 ... 10"] [THREADS=2]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/realizations}
scale=${2:-0.5}
seeds=${3:-"1 2 3 4 5 6 7 8 9 10"}
threads=${4:-2}
bin=build/apps/biaxial/sedrock-biaxial
[ -x $bin ] || bash scripts/build.sh
mkdir -p "$out"
for seed in $seeds; do
  d=$out/seed$seed
  if [ -f "$d/summary.json" ]; then echo "[realizations] seed $seed: complete, kept"; continue; fi
  echo "[realizations] seed $seed"
  $bin --config configs/paper/fig13-17-biaxial.toml --scale "$scale" --rate 2 --seed "$seed" --threads "$threads" \
    --out "$d" 2> "$d.log" || { echo "seed $seed failed: see $d.log" >&2; exit 1; }
done
python3 - "$out" $seeds <<'PY'
import json, sys
out, seeds = sys.argv[1], sys.argv[2:]
rows = []
for s in seeds:
    j = json.load(open(f"{out}/seed{s}/summary.json"))
    rows.append((s, j["n_grains"], j["bonds_per_grain"], 100 * j["strain_at_peak"], j["peak_stress_pa"] / 1e6,
                 j["youngs_modulus_pa"] / 1e9, 100 * j["broken_fraction_at_peak"],
                 100 * j["confining_stress_max_deviation"], j["breaks_at_or_after_0.95_peak_fraction"],
                 j["postpeak_crack_axis_from_load_deg"]))
head = ["seed", "disks", "bonds/disk", "strain at peak (%)", "peak σ1 (MPa)", "E (GPa)", "broken at peak (%)",
        "max σ3 dev. (%)", "breaks ≥ 0.95 ε_peak", "band angle (°)"]
fmt = [str, str, "{:.3f}".format, "{:.3f}".format, "{:.1f}".format, "{:.1f}".format, "{:.2f}".format,
       "{:.2f}".format, "{:.2f}".format, lambda v: "–" if v is None else f"{v:.0f}"]
print("| " + " | ".join(head) + " |")
print("|" + "---|" * len(head))
for r in rows:
    print("| " + " | ".join(f(v) for f, v in zip(fmt, r)) + " |")
rng = ["range", ""] + [f"{fmt[k](min(r[k] for r in rows))}–{fmt[k](max(r[k] for r in rows))}"
                       if all(r[k] is not None for r in rows) else "" for k in range(2, len(head))]
print("| " + " | ".join(rng) + " |")
PY
