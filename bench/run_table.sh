#!/usr/bin/env bash
# The back-to-back benchmark table of docs/benchmarks.md: SED3D, SED3D under Hertz-Mindlin
# (sed3d-hertz, LAMMPS's pair_style granular) and BIAX2D, sedrock on 1 and 2
# threads and LAMMPS (Debian package `lammps`) on 1 and 2 ranks, REPEATS runs each (default 3),
# interleaved so that a drift of the machine's speed hits every code alike. Prints every run
# (particle-timesteps per second, peak resident memory from GNU time) and a markdown table of the
# medians. Run it on an otherwise idle machine:
#   bash bench/run_table.sh [BUILD=build] [REPEATS=3]      (JOBS="sed3d-hertz" for one job)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../build}" && pwd)
repeats=${2:-3}
bench="$build/bench/dem/sedrock-bench"
[ -x "$bench" ] || { echo "no $bench: build first (scripts/test.sh)"; exit 1; }
command -v lmp > /dev/null || { echo "LAMMPS is not installed: apt-get install lammps"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here"/dem/sed3d.data "$here"/dem/sed3d_lammps.in "$here"/dem/sed3d_hertz_lammps.in "$here"/dem/sed3d_init.csv "$here"/dem/biax2d_lammps.in \
   "$here"/dem/biax2d_init.csv "$here"/dem/biax2d.data "$work"/
mkdir -p "$work/out"
cd "$work"
results="$work/results.txt"
: > "$results"
peak_mb() { awk '/Maximum resident set size/ {printf "%.0f", $NF / 1024}' "$1"; }
for rep in $(seq 1 "$repeats"); do
  for job in ${JOBS:-sed3d sed3d-hertz biax2d}; do
    n=$([ $job = biax2d ] && echo 12130 || echo 14000)
    init=$([ $job = biax2d ] && echo biax2d_init.csv || echo sed3d_init.csv)
    deck=$(echo $job | tr - _)_lammps.in
    for t in 1 2; do
      line=$(/usr/bin/time -v -o time.txt "$bench" --job $job --threads $t --init $init 2>/dev/null | tail -1)
      pps=$(echo "$line" | sed -E 's/.*"particle_steps_per_s":([0-9.e+]+).*/\1/')
      echo "$job sedrock-$t $pps $(peak_mb time.txt)" | tee -a "$results"
    done
    for np in 1 2; do
      if [ $np -eq 1 ]; then /usr/bin/time -v -o time.txt lmp -in $deck -var tag r$rep -log log.txt > /dev/null
      else /usr/bin/time -v -o time.txt mpirun --allow-run-as-root -np 2 lmp -in $deck -var tag r$rep -log log.txt > /dev/null; fi
      loop=$(grep "^Loop time" log.txt | awk '{print $4}')
      pps=$(python3 -c "print(f'{$n*20000/$loop:.4g}')")
      # mpirun's peak is the largest single process (one rank): GNU time reports the maximum over
      # the process tree's members, not their sum; doubled for two ranks.
      mb=$(peak_mb time.txt)
      [ $np -eq 2 ] && mb=$((mb * 2))
      echo "$job lammps-$np $pps $mb" | tee -a "$results"
    done
  done
done
echo
python3 - "$results" <<'PY'
import statistics, sys, collections
runs = collections.defaultdict(list)
mem = collections.defaultdict(list)
for line in open(sys.argv[1]):
    job, code, pps, mb = line.split()
    runs[(job, code)].append(float(pps)); mem[(job, code)].append(float(mb))
codes = ["sedrock-1", "sedrock-2", "lammps-1", "lammps-2"]
print("| job | " + " | ".join(codes) + " | sedrock-1 / lammps-1 | sedrock-2 / lammps-2 |")
print("|---|" + "---|" * (len(codes) + 2))
for job in [j for j in ["sed3d", "sed3d-hertz", "biax2d"] if (j, "sedrock-1") in runs]:
    med = {c: statistics.median(runs[(job, c)]) for c in codes}
    cells = [f"{med[c]:.3g} ({statistics.median(mem[(job, c)]):.0f} MB)" for c in codes]
    print(f"| {job} | " + " | ".join(cells) + f" | {med['sedrock-1']/med['lammps-1']:.2f} | {med['sedrock-2']/med['lammps-2']:.2f} |")
print(f"\nmedians of {len(runs[('sed3d','sedrock-1')])} runs; particle-timesteps per second (peak resident memory)")
PY
