#!/usr/bin/env bash
# The examples of examples/python, run as a newcomer would (ctest -L examples): each must finish
# and write its picture. Usage: run_examples.sh OUT_DIR MAKE_SYNTHETIC_CRACKS_EXE (PYTHONPATH set by ctest).
set -euo pipefail
out=$1 synth=$2
here=$(cd "$(dirname "$0")/../../examples/python" && pwd)
py=${PYTHON:-/usr/bin/python3}
rm -rf "$out" && mkdir -p "$out"
"$py" "$here/sediment_and_compact.py" "$out" 2000 > "$out/log.txt" 2>&1
"$py" "$here/cemented_sections.py" "$out/2-compact/pack.csv" "$out/3-cement" >> "$out/log.txt" 2>&1
"$synth" "$out/synthetic" 1 0.5 >> "$out/log.txt" 2>&1
"$py" "$here/compression_curve.py" "$out/synthetic" >> "$out/log.txt" 2>&1
for f in porosity_profiles.png 3-cement/sections.png synthetic/curve_and_D.png; do
  [ -s "$out/$f" ] || { echo "missing picture $out/$f"; cat "$out/log.txt"; exit 1; }
done
echo "examples: $out/porosity_profiles.png $out/3-cement/sections.png $out/synthetic/curve_and_D.png"
