# libFuzzer harnesses for every reader of outside input (docs/reliability.md). Built only with
# -DSEDROCK_FUZZ=ON and clang (scripts/fuzz.sh): the DEM library is compiled with coverage and
# AddressSanitizer + UndefinedBehaviorSanitizer, each harness is linked with -fsanitize=fuzzer.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
set(S ${PROJECT_SOURCE_DIR}/stages/src)
set(A ${PROJECT_SOURCE_DIR}/apps/common)
set(SEDROCK_FUZZ_COMMON ${S}/config.cpp ${S}/dem_config.cpp ${S}/summary.cpp ${S}/output_folder.cpp
    ${A}/cli_options.cpp ${A}/omp_wait_policy.cpp ${A}/run_app.cpp)
# The apps' command lines (apps/common/command_lines.cpp) with the stage readers they merge into.
set(SEDROCK_FUZZ_OPTIONS ${SEDROCK_FUZZ_COMMON} ${A}/command_lines.cpp ${S}/resources.cpp
    ${S}/compression_options.cpp ${S}/diagenesis_options.cpp ${S}/flow_options.cpp)
foreach(h pack_csv cracks_csv stress_strain_csv checkpoint config_toml args biaxial_config diagenesis_options lammps_dump
        flow_options label_tiff)
  set(src fuzz_${h}.cpp)
  if(h STREQUAL "config_toml" OR h STREQUAL "args")
    list(APPEND src ${SEDROCK_FUZZ_COMMON})
  elseif(h STREQUAL "biaxial_config" OR h STREQUAL "diagenesis_options" OR h STREQUAL "flow_options")
    list(APPEND src ${SEDROCK_FUZZ_OPTIONS})
  endif()
  add_executable(fuzz_${h} ${src})
  target_include_directories(fuzz_${h} PRIVATE ${PROJECT_SOURCE_DIR}/stages/include ${A})
  target_link_libraries(fuzz_${h} PRIVATE sedrock::dem tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11)
  if(h STREQUAL "biaxial_config" OR h STREQUAL "diagenesis_options" OR h STREQUAL "flow_options" OR
     h STREQUAL "label_tiff")
    target_link_libraries(fuzz_${h} PRIVATE sedrock::voxel)
  endif()
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
