# Tests of the stage layer (pictures, pack measures, the compression test's reader), of the apps'
# command-line rules, and of the crack-analysis app (sedrock-cracks).
find_package(PNG REQUIRED)
sedrock_add_test(NAME test_apps_plot LABEL unit SOURCES test_plot.cpp LIBS sedrock::stages PNG::PNG)
sedrock_add_test(NAME test_apps_pack_measures LABEL unit SOURCES test_pack_measures.cpp LIBS sedrock::stages)
sedrock_add_test(NAME test_apps_cli_numbers LABEL unit SOURCES test_cli_numbers.cpp LIBS sedrock_appcommon)
sedrock_add_test(NAME test_apps_biaxial_spec LABEL unit SOURCES test_biaxial_spec.cpp LIBS sedrock_appcommon)
# The options the apps share: one declaration, one meaning (parsed directly, and every app's --help).
sedrock_add_test(NAME test_apps_shared_options LABEL unit SOURCES test_shared_options.cpp LIBS sedrock_appcommon)
target_compile_definitions(test_apps_shared_options PRIVATE
  SEDROCK_SEDIMENT_EXE="$<TARGET_FILE:sedrock-sediment>" SEDROCK_COMPACT_EXE="$<TARGET_FILE:sedrock-compact>"
  SEDROCK_BIAXIAL_EXE="$<TARGET_FILE:sedrock-biaxial>" SEDROCK_RECONSTRUCT_EXE="$<TARGET_FILE:sedrock-reconstruct>"
  SEDROCK_DIAGENESIS_EXE="$<TARGET_FILE:sedrock-diagenesis>" SEDROCK_FLOW_EXE="$<TARGET_FILE:sedrock-flow>"
  SEDROCK_CRACKS_EXE="$<TARGET_FILE:sedrock-cracks>" SEDROCK_LAMMPS_EXE="$<TARGET_FILE:sedrock-lammps>"
  SEDROCK_APPS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_apps_shared_options sedrock-sediment sedrock-compact sedrock-biaxial sedrock-reconstruct
  sedrock-diagenesis sedrock-flow sedrock-cracks sedrock-lammps)
add_executable(make_synthetic_cracks make_synthetic_cracks.cpp)
target_link_libraries(make_synthetic_cracks PRIVATE sedrock::dem)
find_package(nlohmann_json REQUIRED)
add_executable(test_cracks_app test_cracks_app.cpp)
target_link_libraries(test_cracks_app PRIVATE sedrock::dem nlohmann_json::nlohmann_json PNG::PNG GTest::gtest GTest::gtest_main)
target_compile_definitions(test_cracks_app PRIVATE
  SEDROCK_CRACKS_EXE="$<TARGET_FILE:sedrock-cracks>"
  SEDROCK_SYNTH_EXE="$<TARGET_FILE:make_synthetic_cracks>"
  SEDROCK_APPS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_cracks_app sedrock-cracks make_synthetic_cracks)
gtest_discover_tests(test_cracks_app TEST_FILTER "CracksApp.*" PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T300})
gtest_discover_tests(test_cracks_app TEST_FILTER "CracksAppErrors.*" TEST_SUFFIX "" PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
# Kill -9 then resume, with a real sedrock-sediment process and signal.
add_executable(test_kill_resume test_kill_resume.cpp)
target_link_libraries(test_kill_resume PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_kill_resume PRIVATE
  SEDROCK_SEDIMENT_EXE="$<TARGET_FILE:sedrock-sediment>"
  SEDROCK_APPS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_kill_resume sedrock-sediment)
gtest_discover_tests(test_kill_resume PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T300} PROCESSORS 2)
# sedrock-reconstruct: the chain killed during compaction and resumed, stages that disagree (verification),
# and its input checks (unit).
add_executable(test_reconstruct test_reconstruct.cpp)
target_link_libraries(test_reconstruct PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_reconstruct PRIVATE
  SEDROCK_RECONSTRUCT_EXE="$<TARGET_FILE:sedrock-reconstruct>"
  SEDROCK_APPS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_reconstruct sedrock-reconstruct)
gtest_discover_tests(test_reconstruct TEST_FILTER "Reconstruct.*" PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T600} PROCESSORS 2)
gtest_discover_tests(test_reconstruct TEST_FILTER "ReconstructErrors.*" TEST_SUFFIX "" PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
# sedrock-flow: closed forms through the app, the summary's keys, no path, no convergence
# (verification), and its input checks (unit).
add_executable(test_flow_app test_flow_app.cpp)
target_link_libraries(test_flow_app PRIVATE sedrock::voxel nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_flow_app PRIVATE
  SEDROCK_FLOW_EXE="$<TARGET_FILE:sedrock-flow>"
  SEDROCK_APPS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_flow_app sedrock-flow)
gtest_discover_tests(test_flow_app TEST_FILTER "FlowApp.*" PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T300})
gtest_discover_tests(test_flow_app TEST_FILTER "FlowAppErrors.*" TEST_SUFFIX "" PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
sedrock_add_test(NAME test_apps_crack_null_model LABEL unit SOURCES test_crack_null_model.cpp LIBS sedrock::stages)
# sedrock-lammps: the exported jobs run by LAMMPS (Debian's lammps, installed by
# scripts/install-deps.sh) and imported back, both engines on one sedimentation (verification), and
# what the export and import refuse (unit).
find_program(SEDROCK_LMP lmp)
find_program(SEDROCK_MPIRUN mpirun)
if(NOT SEDROCK_LMP)
  message(WARNING "LAMMPS (lmp) not found: the LammpsApp tests will fail (bash scripts/install-deps.sh installs it)")
  set(SEDROCK_LMP "lmp-not-found")
endif()
if(NOT SEDROCK_MPIRUN)
  set(SEDROCK_MPIRUN "mpirun-not-found")
endif()
add_executable(test_lammps_app test_lammps_app.cpp)
target_link_libraries(test_lammps_app PRIVATE sedrock::stages nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_lammps_app PRIVATE
  SEDROCK_LAMMPS_EXE="$<TARGET_FILE:sedrock-lammps>"
  SEDROCK_SEDIMENT_EXE="$<TARGET_FILE:sedrock-sediment>"
  SEDROCK_DIAGENESIS_EXE="$<TARGET_FILE:sedrock-diagenesis>"
  SEDROCK_LMP_EXE="${SEDROCK_LMP}"
  SEDROCK_MPIRUN_EXE="${SEDROCK_MPIRUN}"
  SEDROCK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs"
  SEDROCK_APPS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_lammps_app sedrock-lammps sedrock-sediment sedrock-diagenesis)
gtest_discover_tests(test_lammps_app TEST_FILTER "LammpsApp.*" PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T600} PROCESSORS 2)
gtest_discover_tests(test_lammps_app TEST_FILTER "LammpsAppErrors.*" TEST_SUFFIX "" PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
# Tiled diagenesis against the whole image (verification) and its refusals (unit).
add_executable(test_diagenesis_tiles test_diagenesis_tiles.cpp)
target_link_libraries(test_diagenesis_tiles PRIVATE sedrock::stages sedrock_voxel_testpack nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(test_diagenesis_tiles PRIVATE
  SEDROCK_DIAGENESIS_EXE="$<TARGET_FILE:sedrock-diagenesis>"
  SEDROCK_APPS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(test_diagenesis_tiles sedrock-diagenesis)
gtest_discover_tests(test_diagenesis_tiles TEST_FILTER "DiagenesisTiles.*" PROPERTIES LABELS verification TIMEOUT ${SEDROCK_T300} PROCESSORS 2)
gtest_discover_tests(test_diagenesis_tiles TEST_FILTER "DiagenesisTilesErrors.*" TEST_SUFFIX "" PROPERTIES LABELS unit TIMEOUT ${SEDROCK_T300})
