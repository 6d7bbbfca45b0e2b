#!/usr/bin/env bash
# FLOW1 (docs/benchmarks.md): k_z of the central 200 x 200 x 120 voxels (1 x 1 x 0.6 mm) of the
# chain's cemented golden layer, to 1%. In one sitting: the machine's memory bandwidth (a
# STREAM-like triad, 1 and 2 threads), the flow kernel's rate (1 and 2 threads) against the bound it
# implies (ROUNDS interleaved rounds, default 5), sedrock-flow's time to solution and memory (2 threads), and, with --openfoam, simpleFoam
# on the same voxels on 2 ranks.
#   [ROUNDS=5] bash bench/flow/run_flow1.sh IMAGE [OUT=out/flow1] [--openfoam]
# IMAGE: 3-cement/labels.tif of `sedrock-reconstruct --out DIR` (the main job, 800 x 800 x 120).
set -euo pipefail
cd "$(dirname "$0")/../.."
image=${1:?usage: run_flow1.sh IMAGE [OUT] [--openfoam]}
out=${2:-out/flow1}
openfoam=${3:-}
b=build/bench/flow
mkdir -p "$out"
# The central 1 x 1 mm of the layer's 4 x 4 mm footprint (the layer starts 0.5 mm inside the walls).
region="0.0020 0.0030 0.0020 0.0030 0.0022 0.0028"
# The triad and the kernel interleaved, ROUNDS times (default 5): this VM's bandwidth can jump
# between levels within minutes, so each round's share is taken against its own triad, and the
# median round is reported (docs/benchmarks.md).
echo "== triad and kernel rate, interleaved (voxels 300-500 x 300-500 x 0-120 of the layer)"
echo "round,threads,triad_gb_per_s,mnups,share_of_bound" > "$out/kernel_rounds.csv"
for round in $(seq 1 "${ROUNDS:-5}"); do
  for t in 1 2; do
    triad=$(OMP_NUM_THREADS=$t $b/stream_triad 512 | tail -1 | cut -d, -f4)
    line=$($b/bench_flow "$image" 300 $t 300 500 300 500 0 120 --triad "$triad" | tail -1)
    echo "$round,$t,$triad,$(echo "$line" | cut -d, -f7),$(echo "$line" | cut -d, -f10)" | tee -a "$out/kernel_rounds.csv"
  done
done
python3 - "$out/kernel_rounds.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for t in ("1", "2"):
    r = [x for x in rows if x["threads"] == t]
    sh = [float(x["share_of_bound"]) for x in r]
    print(f"{t} thread(s): kernel median {statistics.median(float(x['mnups']) for x in r):.1f} MNUPS, "
          f"share median {statistics.median(sh):.0%} (range {min(sh):.0%}-{max(sh):.0%}), "
          f"triad {min(float(x['triad_gb_per_s']) for x in r):.1f}-{max(float(x['triad_gb_per_s']) for x in r):.1f} GB/s")
PY
echo "== time to solution (2 threads)"
/usr/bin/time -v build/apps/flow/sedrock-flow --image "$image" --region $region --axis z --threads 2 \
  --out "$out/sedrock" ${openfoam:+--export-openfoam "$out/openfoam"} 2> "$out/sedrock.log"
grep -E "Elapsed|Maximum resident" "$out/sedrock.log"
python3 - "$out/sedrock" <<'PY'
import csv, json, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json"))
rows = list(csv.DictReader(l for l in open(d + "/convergence_z.csv") if not l.startswith("#")))
k = float(rows[-1]["k_m2"])
# The first check after which k stays within 1% of the converged value.
t1 = next(float(r["elapsed_s"]) for i, r in enumerate(rows) if all(abs(float(q["k_m2"]) / k - 1) < 0.01 for q in rows[i:]))
print(json.dumps({"k_z_m2": k, "k_z_darcy": s["permeability_darcy"]["z"], "porosity": s["porosity"],
                  "steps": s["iterations"]["flow"]["z"], "wall_seconds": s["wall_seconds"],
                  "seconds_to_within_1pct": t1, "nodes": s["fluid_nodes"]["z"]}, indent=2))
PY
if [ -n "$openfoam" ]; then
  echo "== simpleFoam, 2 ranks"
  # OpenFOAM's bashrc reads the caller's arguments as its own: source it with none.
  set +u --
  # shellcheck disable=SC1091
  . /usr/share/openfoam/etc/bashrc 2> /dev/null || true
  set -u
  /usr/bin/time -v "$out/openfoam/Allrun" 2 2> "$out/openfoam.time"
  grep -E "Elapsed|Maximum resident" "$out/openfoam.time"
  # simpleFoam's k at every iteration (its flux and reservoir-layer pressures are logged each
  # iteration), and the solver time at which it came within 1% of its final value for good.
  python3 - "$out/openfoam" <<'PY'
import glob, json, os, re, sys
d = sys.argv[1]
src = open(os.path.join(d, "permeability.py")).read()
nu, L, A = (float(x) for x in re.search(r"^nu, L, A, dp_patch = ([^,]+), ([^,]+), ([^,]+),", src, re.M).groups())
def series(name):
    f = sorted(glob.glob(os.path.join(d, "postProcessing", name, "*", "*.dat")))[-1]
    return {int(float(r[0])): float(r[1]) for r in (l.split() for l in open(f) if l.strip() and not l.startswith("#"))}
qi, qo, pi, po = (series(n) for n in ("flux_inlet", "flux_outlet", "p_inlet_layer", "p_outlet_layer"))
its = sorted(set(qi) & set(qo) & set(pi) & set(po))
k = {i: nu * 0.5 * (abs(qi[i]) + abs(qo[i])) * L / (A * (pi[i] - po[i])) for i in its}
kf = k[its[-1]]
first = next(i for n, i in enumerate(its) if all(abs(k[j] / kf - 1) < 0.01 for j in its[n:]))
times, it = {}, None
for line in open(os.path.join(d, "log.simpleFoam")):
    m = re.match(r"^Time = (\d+)", line)
    if m: it = int(m.group(1))
    m = re.match(r"^ExecutionTime = ([0-9.e+-]+) s", line)
    if m and it is not None: times[it] = float(m.group(1))
print(json.dumps({"k_z_m2": kf, "iterations": its[-1], "solver_seconds": times.get(its[-1]),
                  "iterations_to_within_1pct": first, "solver_seconds_to_within_1pct": times.get(first)}, indent=2))
PY
fi
