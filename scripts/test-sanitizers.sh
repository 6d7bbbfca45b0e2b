#!/usr/bin/env bash
# The sanitizer tier: a build with AddressSanitizer + UndefinedBehaviorSanitizer (CMake build type
# Asan, build-asan/) running the unit and verification tiers. Any report fails the run (UBSan halts
# on the first error; ASan's leak check is on). The golden tier stays Release (scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Asan -DSEDROCK_BUILD_BENCH=OFF > /dev/null
cmake --build build-asan -j"$(nproc)" 2>&1 | grep -E "warning:|error:" || true
cmake --build build-asan -j"$(nproc)" > /dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Left to the Release tier, because the code they run is run here by smaller tests and a sanitizer
# run of each was clean (docs/reliability.md, "Sanitizer tier"):
# - the two whole-chain runs of sedrock-reconstruct (Reconstruct.*, 6 minutes here, both cores):
#   their stage code runs through the single-stage app tests;
# - HexLattice.ModuliMatchTheClosedForm (190 s here, 8 s in Release): bonded lattices under load;
#   the bond law, its breaks and the cement bonds run in BondLaw.*, BondedPair.*, CementBond.*;
# - CompressionTest.RestartInTheMiddleEqualsTheUninterruptedRun (188 s): the compression test's
#   driver and servo run in CompressionTest.ServoHoldsTheConfiningStress, its checkpoints in
#   Verification.RestartIsBitwiseIdentical and KillResume.*;
# - Protocols.CompactionH0RulesMeasureFromTheirOwnHeight (80 s): the wall compaction runs in
#   Protocols.CompactionAlongTwoAxesReachesReduction;
# - Hardening.CompactionThatPushesAGrainThroughTheWallStopsWithItsCause (an 800-grain sedimentation
#   and compaction, 11 s in Release): the pack check it reaches runs in
#   PackIO.CheckPackGivesAPackInMemoryTheReadersChecks, the compaction in Protocols.*;
# - LammpsApp.SameSedimentationBothEngines (266 s here, 33 s in Release: a 5,000-grain
#   sedimentation): sedrock-lammps's export and import run in LammpsApp.ExportRunImportRoundTrip
#   and PeriodicSidesRoundTrip, the sedimentation in the single-stage tests.
slow='^(Reconstruct\.|LammpsApp\.SameSedimentationBothEngines$|HexLattice\.ModuliMatchTheClosedForm$|CompressionTest\.RestartInTheMiddleEqualsTheUninterruptedRun$|Protocols\.CompactionH0RulesMeasureFromTheirOwnHeight$|Hardening\.CompactionThatPushesAGrainThroughTheWallStopsWithItsCause$)'
ctest --test-dir build-asan -L "unit|verification" -E "$slow" --output-on-failure -j"$(nproc)" "$@"
