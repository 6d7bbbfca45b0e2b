#!/usr/bin/env bash
# The sed3d benchmark, sedrock and the peers back to back on this machine:
#   bash bench/run_sed3d.sh [BUILD=build]
# sedrock-bench on 1 and 2 threads; LAMMPS (Debian package `lammps`) on 1 and 2 ranks and LIGGGHTS
# on 1 when installed. Prints particle-timesteps per second and the central packing fraction
# (bench/dem/packing.py) of each final state. Run it on an otherwise idle machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../build}
work=$(mktemp -d)
cp "$here"/dem/sed3d.data "$here"/dem/sed3d_lammps.in "$here"/dem/sed3d_liggghts.in "$work"/
mkdir -p "$work/out"
py=/usr/bin/python3
for t in 1 2; do
  line=$("$build/bench/dem/sedrock-bench" --job sed3d --threads $t --final "$work/out/sedrock_t$t.csv")
  echo "sedrock threads=$t: $line"
  $py "$here/dem/packing.py" "$work/out/sedrock_t$t.csv"
done
if command -v lmp >/dev/null; then
  cd "$work"
  for np in 1 2; do
    if [ $np -eq 1 ]; then lmp -in sed3d_lammps.in -var tag np1 -log log.np1 >/dev/null
    else mpirun --allow-run-as-root -np 2 lmp -in sed3d_lammps.in -var tag np2 -log log.np2 >/dev/null; fi
    loop=$(grep "^Loop time" log.np$np | awk '{print $4}')
    echo "lammps ranks=$np: loop ${loop} s, particle_steps_per_s $($py -c "print(f'{14000*20000/$loop:.4g}')")"
    $py "$here/dem/packing.py" out/sed3d_np$np.dump
  done
else
  echo "lammps not installed (apt-get install lammps) — peer figures: see docs/benchmarks.md"
fi
if command -v liggghts >/dev/null; then
  cd "$work"
  liggghts -in sed3d_liggghts.in -var tag lig1 -log log.lig1 >/dev/null
  loop=$(grep "^Loop time" log.lig1 | awk '{print $4}')
  echo "liggghts ranks=1: loop ${loop} s, particle_steps_per_s $($py -c "print(f'{14000*20000/$loop:.4g}')")"
  $py "$here/dem/packing.py" out/sed3d_lig1.dump
fi
rm -rf "$work"
