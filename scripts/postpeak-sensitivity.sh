#!/usr/bin/env bash
# Why does sedrock's compression test soften faster after the peak than the paper's (issue 19,
# part 1; docs/compression-test.md, "The curve after the peak")? One bonded specimen, saved once
# (genesis.bin), tested again with one setting changed at a time: platen friction, a quarter of the
# strain rate (or half: variant rate_half, the cheaper full-scale check), local damping 0.7, half
# and 1.5 times the spread of the bond strengths (drawn again on the same bonds), shear-to-normal
# strength ratios 1 and 2, half the servo gain, no integral servo term; and a new specimen of
# aspect 2:1 (its own genesis, the same seed). rate_half is not among "all". Then a Markdown
# table of σ̄ = σ1/max σ1 at the paper's ten strains, the peak and the broken fraction at 0.714%
# (scripts/sensitivity_table.py). A complete variant (its summary.json) is not run again.
#   bash scripts/postpeak-sensitivity.sh [OUT=out/sensitivity] [SCALE=0.5] [RATE=2] [VARIANTS="all"] [THREADS=2] [GENESIS=]
# CI scale (the golden test's specimen): about 15 minutes on 2 cores. Full scale:
#   bash scripts/postpeak-sensitivity.sh out/sensitivity-full 1 1 "baseline platen_friction ..." 2 out/paper/biaxial/genesis.bin
# (about 11 minutes a variant at 1/s; GENESIS reuses a saved specimen instead of making one).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/sensitivity}
scale=${2:-0.5}
rate=${3:-2}
variants=${4:-all}
threads=${5:-2}
genesis=${6:-}
bin=build/apps/biaxial/sedrock-biaxial
cfg=configs/paper/fig13-17-biaxial.toml
[ -x $bin ] || bash scripts/build.sh
mkdir -p "$out"
all="baseline platen_friction_0.3 rate_quarter damping_0.7 spread_half spread_1.5x ratio_1 ratio_2 servo_half_gain servo_no_integral aspect_2"
[ "$variants" = all ] && variants=$all
end=0.0075  # past the last of the paper's strains (0.714%)

# The baseline makes (or is given) the specimen every other variant but the aspect tests again.
if [ -z "$genesis" ]; then
  if [ ! -f "$out/baseline/summary.json" ]; then
    echo "[sensitivity] baseline (makes the specimen)"
    $bin --config $cfg --scale "$scale" --rate "$rate" --threads "$threads" --max-strain $end \
      --out "$out/baseline" 2> "$out/baseline.log" || { echo "baseline failed: see $out/baseline.log" >&2; exit 1; }
  fi
  genesis=$out/baseline/genesis.bin
fi

# variant → extra TOML (appended to the paper's config) and extra flags
toml_of() {
  case $1 in
    platen_friction_0.3) printf '[test]\nplaten_friction = 0.3\n' ;;
    damping_0.7) printf '[material]\nlocal_damping = 0.7\n' ;;
    spread_half) printf '[bonds]\nredraw = true\nnormal_strength_sd_pa = 17.5e6\nshear_strength_sd_pa = 10e6\n' ;;
    spread_1.5x) printf '[bonds]\nredraw = true\nnormal_strength_sd_pa = 52.5e6\nshear_strength_sd_pa = 30e6\n' ;;
    ratio_1) printf '[bonds]\nredraw = true\nshear_strength_mean_pa = 110e6\n' ;;
    ratio_2) printf '[bonds]\nredraw = true\nshear_strength_mean_pa = 220e6\n' ;;
    servo_half_gain) printf '[test]\nservo_alpha = 0.25\n' ;;
    servo_no_integral) printf '[test]\nservo_integral_gain = 0.0\n' ;;
    aspect_2) printf '[specimen]\nheight_m = 0.080\nn_grains = 16173\n' ;;  # 12,130 x 80/60: the same packing
    *) printf '' ;;
  esac
}

# The paper's config with a variant's keys merged into its sections (a section may appear once).
merge() {
  /usr/bin/env python3 - "$cfg" "$1" <<'PY'
import re, sys
base, extra = open(sys.argv[1]).read(), sys.argv[2]
section = None
for line in extra.splitlines():
    m = re.match(r"\[(\w+)\]", line)
    if m: section = m.group(1); continue
    key = line.split("=")[0].strip()
    pat = re.compile(r"(\[" + section + r"\]\n(?:(?!\[).*\n)*?)" + re.escape(key) + r" *=.*\n")
    if pat.search(base): base = pat.sub(lambda mm: mm.group(1) + line + "\n", base, count=1)
    else: base = re.sub(r"(\[" + section + r"\]\n)", lambda mm: mm.group(1) + line + "\n", base, count=1)
print(base, end="")
PY
}

for v in $variants; do
  [ "$v" = baseline ] && [ -f "$out/baseline/summary.json" ] && continue
  d=$out/$v
  if [ -f "$d/summary.json" ]; then echo "[sensitivity] $v: complete, kept"; continue; fi
  merge "$(toml_of "$v")" > "$out/$v.toml"
  r=$rate
  [ "$v" = rate_quarter ] && r=$(python3 -c "print($rate / 4)")
  [ "$v" = rate_half ] && r=$(python3 -c "print($rate / 2)")
  src=(--genesis "$genesis")
  [ "$v" = aspect_2 ] && src=()
  echo "[sensitivity] $v"
  $bin --config "$out/$v.toml" --scale "$scale" --rate "$r" --threads "$threads" --max-strain $end "${src[@]}" \
    --out "$d" 2> "$d.log" || { echo "$v failed: see $d.log" >&2; exit 1; }
done
python3 scripts/sensitivity_table.py "$out" $variants
