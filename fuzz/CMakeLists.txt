# libFuzzer harnesses for every reader of outside input (docs/reliability.md). Built only with
# -DSEDROCK_FUZZ=ON and clang (scripts/fuzz.sh): the DEM library is compiled with coverage and
# AddressSanitizer + UndefinedBehaviorSanitizer, each harness is linked with -fsanitize=fuzzer.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
set(SEDROCK_FUZZ_COMMON ${PROJECT_SOURCE_DIR}/apps/common/config.cpp ${PROJECT_SOURCE_DIR}/apps/common/dem_config.cpp
    ${PROJECT_SOURCE_DIR}/apps/common/summary.cpp ${PROJECT_SOURCE_DIR}/apps/common/cli_options.cpp
    ${PROJECT_SOURCE_DIR}/apps/common/omp_wait_policy.cpp ${PROJECT_SOURCE_DIR}/apps/common/output_folder.cpp)
foreach(h pack_csv cracks_csv stress_strain_csv checkpoint config_toml args biaxial_config diagenesis_options
        flow_options label_tiff)
  set(src fuzz_${h}.cpp)
  if(h STREQUAL "config_toml" OR h STREQUAL "args")
    list(APPEND src ${SEDROCK_FUZZ_COMMON})
  elseif(h STREQUAL "biaxial_config")
    list(APPEND src ${SEDROCK_FUZZ_COMMON} ${PROJECT_SOURCE_DIR}/apps/common/resources.cpp
         ${PROJECT_SOURCE_DIR}/apps/biaxial/options.cpp)
  elseif(h STREQUAL "diagenesis_options")
    list(APPEND src ${SEDROCK_FUZZ_COMMON} ${PROJECT_SOURCE_DIR}/apps/common/diagenesis_options.cpp)
  elseif(h STREQUAL "flow_options")
    list(APPEND src ${SEDROCK_FUZZ_COMMON} ${PROJECT_SOURCE_DIR}/apps/common/flow_options.cpp)
  endif()
  add_executable(fuzz_${h} ${src})
  target_include_directories(fuzz_${h} PRIVATE ${PROJECT_SOURCE_DIR}/apps/common)
  # Both apps have an options.hpp: each harness sees only its own app's folder.
  if(h STREQUAL "biaxial_config")
    target_include_directories(fuzz_${h} PRIVATE ${PROJECT_SOURCE_DIR}/apps/biaxial)
  endif()
  target_link_libraries(fuzz_${h} PRIVATE sedrock::dem tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11)
  if(h STREQUAL "diagenesis_options" OR h STREQUAL "flow_options" OR h STREQUAL "label_tiff")
    target_link_libraries(fuzz_${h} PRIVATE sedrock::voxel)
  endif()
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
