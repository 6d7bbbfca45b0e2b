#!/usr/bin/env bash
# A pack beyond sedrock's own scale (issue 22; docs/scale.md): the Fig. 4 sedimentation of GRAINS
# grains (the paper's height, the footprint scaled) and its Fig. 5 wall compaction by 18.8%, run by
# the exported LAMMPS job on RANKS ranks, imported, then cemented (κ solved for 18%) over the
# golden layer at 5 µm by sedrock-diagenesis within MEMORY (tiles where it does not fit). Each
# stage's wall time and peak memory (GNU time) go to OUT/stages.tsv.
#   bash scripts/lammps-scale.sh [OUT=out/scale] [GRAINS=100000] [RANKS=2] [MEMORY=8G]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
out=${1:-out/scale}
grains=${2:-100000}
ranks=${3:-2}
memory=${4:-8G}
bin=$root/build/apps
sed_cfg=$root/configs/lammps/fig4-no-spin-drag.toml
cmp_cfg=$root/configs/lammps/fig5-no-spin-drag.toml
[ -x $bin/lammps/sedrock-lammps ] || bash scripts/build.sh
command -v lmp >/dev/null || { echo "LAMMPS (lmp) is not installed: bash scripts/install-deps.sh" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "GNU time (/usr/bin/time) is needed: apt-get install time" >&2; exit 2; }
mkdir -p "$out"
cd "$out"
mpi="mpirun --allow-run-as-root --oversubscribe -np $ranks"
tsv=$(pwd)/stages.tsv
timed() {  # timed NAME COMMAND...: wall seconds and peak resident KiB (of the largest process) into stages.tsv
  local name=$1; shift
  /usr/bin/time -f "$name\t%e\t%M" -a -o "$tsv" "$@"
}
[ -f "$tsv" ] || printf 'stage\twall_s\tpeak_rss_kib\n' > "$tsv"
if [ ! -f sed-imp/summary.json ]; then
  $bin/lammps/sedrock-lammps export --config $sed_cfg --stage sediment --grains $grains --out sed
  (cd sed && timed "lammps sediment ($ranks ranks)" $mpi lmp -in in.lammps > out.txt)
  timed "import sediment" $bin/lammps/sedrock-lammps import --dump sed/final.dump --config $sed_cfg --out sed-imp
fi
if [ ! -f cmp-imp/summary.json ]; then
  $bin/lammps/sedrock-lammps export --config $cmp_cfg --stage compact --pack sed-imp/pack.csv --out cmp
  (cd cmp && timed "lammps compact ($ranks ranks)" $mpi lmp -in in.lammps > out.txt)
  timed "import compact" $bin/lammps/sedrock-lammps import --dump cmp/final.dump --config $cmp_cfg --out cmp-imp
fi
if [ ! -f cem/summary.json ]; then
  layer=$(/usr/bin/python3 -c "import json; print(','.join(repr(v) for v in json.load(open('cmp-imp/summary.json'))['layer_m']))")
  timed "diagenesis ($memory)" $bin/diagenesis/sedrock-diagenesis --pack cmp-imp/pack.csv --region "$layer" --voxel 5e-6 \
    --target-porosity 0.18 --max-memory $memory --out cem
fi
cat "$tsv"
