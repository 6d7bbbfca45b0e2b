#!/usr/bin/env bash
# Build the libFuzzer harnesses (clang, ASan + UBSan) and run each on a fresh copy of its seed
# corpus in fuzz/corpus/: by default RUNS executions (200,000) with a fixed seed, so that CI runs
# the same inputs every time; with a number of SECONDS instead ("60s"), for that long with a random
# seed (the two harnesses that write a config file per input run a quarter of RUNS). A crash, leak, hang (-timeout) or allocation blow-up (-rss_limit_mb, -malloc_limit_mb)
# stops the script with the reproducer in build-fuzz/artifacts/.
#   scripts/fuzz.sh [RUNS | SECONDSs] [-- extra libFuzzer flags]
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-200000}
shift || true
case "$budget" in
  *s) limit="-max_total_time=${budget%s}" ;;
  *) limit="-runs=$budget -seed=1" ;;
esac
[ "${1:-}" = "--" ] && shift
mkdir -p build-fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSEDROCK_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo > build-fuzz/build.log
cmake --build build-fuzz -j"$(nproc)" >> build-fuzz/build.log || { tail -30 build-fuzz/build.log; exit 1; }
# One harness: a fresh copy of its corpus, its own log; returns libFuzzer's status.
fuzz_one() {
  local h=$1 lim=$limit
  # The four harnesses that read a file by path write one per input (~1,200 executions/s
  # against 7,000-50,000 for the others): a quarter of the executions keeps each near a minute.
  case "$h:$budget" in
    biaxial_config:*s | diagenesis_options:*s | flow_options:*s | label_tiff:*s) ;;
    biaxial_config:* | diagenesis_options:* | flow_options:* | label_tiff:*) lim="-runs=$((budget / 4)) -seed=1" ;;
  esac
  local work=build-fuzz/corpus/$h
  rm -rf "$work"
  mkdir -p "$work" build-fuzz/artifacts
  cp fuzz/corpus/$h/* "$work"/
  # shellcheck disable=SC2086
  build-fuzz/fuzz/fuzz_$h $lim -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/$h- "${extra[@]}" "$work" \
    > build-fuzz/fuzz_$h.log 2>&1
}
extra=("$@")
harnesses=(pack_csv cracks_csv stress_strain_csv checkpoint config_toml args biaxial_config diagenesis_options flow_options
           label_tiff lammps_dump)
# The harnesses are single-threaded and independent: as many at once as there are cores (each with
# its own seed, corpus copy and log, so a run's inputs do not depend on what runs beside it).
jobs_max=$(nproc)
declare -A pid_of
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
  echo "== fuzz_$h"
  fuzz_one "$h" &
  pid_of[$h]=$!
done
failed=0
for h in "${harnesses[@]}"; do
  rc=0
  wait "${pid_of[$h]}" || rc=$?
  echo "== fuzz_$h: rc $rc"
  grep -E "DONE|stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY|ERROR" build-fuzz/fuzz_$h.log || true
  if [ "$rc" -ne 0 ]; then
    tail -40 build-fuzz/fuzz_$h.log
    echo "fuzz_$h failed (rc $rc): reproducer in build-fuzz/artifacts/"
    failed=1
  fi
done
exit $failed
