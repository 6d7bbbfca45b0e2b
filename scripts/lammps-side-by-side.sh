#!/usr/bin/env bash
# The same job both ways (issue 22; docs/lammps.md, "The same job both ways"): the Fig. 4
# sedimentation and the Fig. 5 wall compaction by 18.8%, without the drag on the spin, run by
# sedrock and by the exported LAMMPS job on 1 and 2 ranks; both compactions start from sedrock's
# settled pack. Then the Markdown table (scripts/lammps_table.py). A finished run is not run again.
#   bash scripts/lammps-side-by-side.sh [OUT=out/lammps-sbs] [GRAINS=14000] [THREADS=2] [LAW=linear]
# 14,000 grains: about 20 minutes on 2 cores. LAW = hertz runs the Hertz-Mindlin configs
# (configs/lammps/fig4-hertz-no-spin-drag.toml, fig5-hertz-no-spin-drag.toml; docs/contact-laws.md).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
out=${1:-out/lammps-sbs}
grains=${2:-14000}
threads=${3:-2}
law=${4:-linear}
bin=$root/build/apps
case $law in
  linear) sed_cfg=$root/configs/lammps/fig4-no-spin-drag.toml; cmp_cfg=$root/configs/lammps/fig5-no-spin-drag.toml ;;
  hertz) sed_cfg=$root/configs/lammps/fig4-hertz-no-spin-drag.toml; cmp_cfg=$root/configs/lammps/fig5-hertz-no-spin-drag.toml ;;
  *) echo "LAW must be linear or hertz, got '$law'" >&2; exit 2 ;;
esac
[ -x $bin/lammps/sedrock-lammps ] || bash scripts/build.sh
command -v lmp >/dev/null || { echo "LAMMPS (lmp) is not installed: bash scripts/install-deps.sh" >&2; exit 2; }
mkdir -p "$out"
cd "$out"
mpi="mpirun --allow-run-as-root --oversubscribe"
if [ ! -f sr-sed/summary.json ]; then
  $bin/sediment/sedrock-sediment --config $sed_cfg --grains $grains --threads $threads --out sr-sed
fi
if [ ! -f sr-cmp/summary.json ]; then
  $bin/compact/sedrock-compact --pack sr-sed/pack.csv --config $cmp_cfg --threads $threads --out sr-cmp
fi
for np in 1 2; do
  if [ ! -f lmp$np-sed-imp/summary.json ]; then
    $bin/lammps/sedrock-lammps export --config $sed_cfg --stage sediment --grains $grains --out lmp$np-sed
    (cd lmp$np-sed && $mpi -np $np lmp -in in.lammps > out.txt)
    $bin/lammps/sedrock-lammps import --dump lmp$np-sed/final.dump --config $sed_cfg --out lmp$np-sed-imp
  fi
  if [ ! -f lmp$np-cmp-imp/summary.json ]; then
    $bin/lammps/sedrock-lammps export --config $cmp_cfg --stage compact --pack sr-sed/pack.csv --out lmp$np-cmp
    (cd lmp$np-cmp && $mpi -np $np lmp -in in.lammps > out.txt)
    $bin/lammps/sedrock-lammps import --dump lmp$np-cmp/final.dump --config $cmp_cfg --out lmp$np-cmp-imp
  fi
done
/usr/bin/python3 $root/scripts/lammps_table.py .
