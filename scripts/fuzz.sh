#!/usr/bin/env bash
# Build the libFuzzer harnesses (clang, ASan + UBSan) and run each for SECONDS (default 60) on a
# copy of its seed corpus in fuzz/corpus/. A crash, leak, hang (-timeout) or allocation blow-up
# (-rss_limit_mb, -malloc_limit_mb) stops the script with the reproducer in build-fuzz/.
#   scripts/fuzz.sh [SECONDS] [-- extra libFuzzer flags, e.g. -runs=1000000]
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
[ "${1:-}" = "--" ] && shift
mkdir -p build-fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSEDROCK_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo > build-fuzz/build.log
cmake --build build-fuzz -j"$(nproc)" >> build-fuzz/build.log || { tail -30 build-fuzz/build.log; exit 1; }
for h in pack_csv cracks_csv stress_strain_csv checkpoint config_toml args; do
  work=build-fuzz/corpus/$h
  mkdir -p "$work" build-fuzz/artifacts
  cp -n fuzz/corpus/$h/* "$work"/ 2>/dev/null || true
  echo "== fuzz_$h: ${secs} s"
  rc=0
  build-fuzz/fuzz/fuzz_$h -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/$h- "$@" "$work" \
    > build-fuzz/fuzz_$h.log 2>&1 || rc=$?
  grep -E "DONE|stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY|ERROR" build-fuzz/fuzz_$h.log || true
  if [ "$rc" -ne 0 ]; then
    tail -40 build-fuzz/fuzz_$h.log
    echo "fuzz_$h failed (rc $rc): reproducer in build-fuzz/artifacts/"
    exit 1
  fi
done
