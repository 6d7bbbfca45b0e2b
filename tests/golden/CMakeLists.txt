# Golden values from the paper at a CI scale: the apps run end to end and their summary.json is
# checked. The sedimentation suite leaves its pack for the compaction suite (ctest fixture).
find_package(nlohmann_json REQUIRED)
set(SEDROCK_GOLDEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/runs)
foreach(t sediment compaction periodic chain rock app_errors probe_findings)
  if(t STREQUAL app_errors)
    set(src test_app_errors.cpp)
  elseif(t STREQUAL probe_findings)
    set(src test_probe_findings.cpp)
  else()
    set(src test_golden_${t}.cpp)
  endif()
  add_executable(test_golden_${t} ${src} golden_util.cpp)
  target_link_libraries(test_golden_${t} PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_golden_${t} PRIVATE
    SEDROCK_SEDIMENT_EXE="$<TARGET_FILE:sedrock-sediment>"
    SEDROCK_COMPACT_EXE="$<TARGET_FILE:sedrock-compact>"
    SEDROCK_DIAGENESIS_EXE="$<TARGET_FILE:sedrock-diagenesis>"
    SEDROCK_RECONSTRUCT_EXE="$<TARGET_FILE:sedrock-reconstruct>"
    SEDROCK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
    SEDROCK_GOLDEN_DIR="${SEDROCK_GOLDEN_DIR}")
  add_dependencies(test_golden_${t} sedrock-sediment sedrock-compact sedrock-diagenesis sedrock-reconstruct)
endforeach()
gtest_discover_tests(test_golden_sediment PROPERTIES LABELS golden TIMEOUT ${SEDROCK_T900} FIXTURES_SETUP golden_poly_pack)
gtest_discover_tests(test_golden_compaction PROPERTIES LABELS golden TIMEOUT ${SEDROCK_T900} FIXTURES_REQUIRED golden_poly_pack)
gtest_discover_tests(test_golden_chain PROPERTIES LABELS golden TIMEOUT ${SEDROCK_T900} FIXTURES_REQUIRED golden_poly_pack)
gtest_discover_tests(test_golden_periodic PROPERTIES LABELS golden TIMEOUT ${SEDROCK_T900})
# The rock's own test runs with two threads: PROCESSORS 2 (see the compression-test runs below).
gtest_discover_tests(test_golden_rock PROPERTIES LABELS golden TIMEOUT ${SEDROCK_T900} PROCESSORS 2)
gtest_discover_tests(test_golden_app_errors PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
# Input checks are unit tier; the two that run sedrock-sediment and compare packs byte for byte
# (a resumed run, a run checkpointed by the clock) are verification.
gtest_discover_tests(test_golden_probe_findings
                     TEST_FILTER "-ProbeFindings.CheckpointsCarryTheirProducerBoxAndSeed:ProbeFindings.WallClockCheckpointInterval"
                     PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
gtest_discover_tests(test_golden_probe_findings
                     TEST_FILTER "ProbeFindings.CheckpointsCarryTheirProducerBoxAndSeed:ProbeFindings.WallClockCheckpointInterval"
                     TEST_SUFFIX "" PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T300})

# The compression test (sedrock-biaxial) and its crack analysis (sedrock-cracks), CI scale.
add_executable(test_golden_biaxial test_golden_biaxial.cpp golden_util.cpp)
target_link_libraries(test_golden_biaxial PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_golden_biaxial PRIVATE
  SEDROCK_BIAXIAL_EXE="$<TARGET_FILE:sedrock-biaxial>"
  SEDROCK_CRACKS_EXE="$<TARGET_FILE:sedrock-cracks>"
  SEDROCK_CALIBRATE_EXE="$<TARGET_FILE:sedrock-calibrate>"
  SEDROCK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  SEDROCK_GOLDEN_DIR="${SEDROCK_GOLDEN_DIR}")
add_dependencies(test_golden_biaxial sedrock-biaxial sedrock-cracks sedrock-calibrate)
# The two CI-scale runs use two OpenMP threads each, and PROCESSORS 2 gives them both of ctest's
# slots. Before the apps' threads stopped spinning at their barriers (apps/common/omp_wait_policy.hpp)
# two such runs on 2 cores slowed each other past the timeout; now they share in proportion, but
# a shared 2-thread run still loses about a fifth to its barriers: run side by side (without
# PROCESSORS 2) the Release ctest took 882 s against 797 s (docs/reliability.md, "CI time").
gtest_discover_tests(test_golden_biaxial TEST_FILTER "BiaxialRun.*:TriaxialRun.*"
                     PROPERTIES LABELS golden TIMEOUT ${SEDROCK_T900} PROCESSORS 2)
gtest_discover_tests(test_golden_biaxial TEST_FILTER "Calibrate.*" TEST_SUFFIX ""
                     PROPERTIES LABELS golden TIMEOUT ${SEDROCK_T900})
add_executable(test_biaxial_errors test_biaxial_errors.cpp golden_util.cpp)
target_link_libraries(test_biaxial_errors PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_biaxial_errors PRIVATE SEDROCK_BIAXIAL_EXE="$<TARGET_FILE:sedrock-biaxial>"
  SEDROCK_GOLDEN_DIR="${SEDROCK_GOLDEN_DIR}")
add_dependencies(test_biaxial_errors sedrock-biaxial)
gtest_discover_tests(test_biaxial_errors PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})

# The classes of bad input of issue 21, one test a class (unit tier): every app's executable.
add_executable(test_hardening test_hardening.cpp golden_util.cpp)
target_link_libraries(test_hardening PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_hardening PRIVATE
  SEDROCK_SEDIMENT_EXE="$<TARGET_FILE:sedrock-sediment>"
  SEDROCK_COMPACT_EXE="$<TARGET_FILE:sedrock-compact>"
  SEDROCK_DIAGENESIS_EXE="$<TARGET_FILE:sedrock-diagenesis>"
  SEDROCK_RECONSTRUCT_EXE="$<TARGET_FILE:sedrock-reconstruct>"
  SEDROCK_BIAXIAL_EXE="$<TARGET_FILE:sedrock-biaxial>"
  SEDROCK_CALIBRATE_EXE="$<TARGET_FILE:sedrock-calibrate>"
  SEDROCK_CRACKS_EXE="$<TARGET_FILE:sedrock-cracks>"
  SEDROCK_FLOW_EXE="$<TARGET_FILE:sedrock-flow>"
  SEDROCK_FIG8_EXE="$<TARGET_FILE:sedrock-fig8-demo>"
  SEDROCK_GOLDEN_DIR="${SEDROCK_GOLDEN_DIR}")
add_dependencies(test_hardening sedrock-sediment sedrock-compact sedrock-diagenesis sedrock-reconstruct sedrock-biaxial
                 sedrock-calibrate sedrock-cracks sedrock-flow sedrock-fig8-demo)
gtest_discover_tests(test_hardening PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
