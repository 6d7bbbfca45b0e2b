# sedrock: dynamic reconstruction of sedimentary rock (Jin, Patzek & Silin 2004).
cmake_minimum_required(VERSION 3.20)
project(sedrock VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Sanitizer build type: cmake -DCMAKE_BUILD_TYPE=Asan
# -g1: line tables only (file:line in every sanitizer report) at a fraction of -g's compile and
# link time for the OpenVDB and CGAL translation units.
set(CMAKE_CXX_FLAGS_ASAN "-O2 -g1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")

option(SEDROCK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SEDROCK_BUILD_APPS "Build the experiment apps" ON)
option(SEDROCK_BUILD_BENCH "Build the benchmarks" ON)
option(SEDROCK_BUILD_PYTHON "Build the Python package sedrock (pybind11; not in the Asan build type)" ON)
option(SEDROCK_NATIVE "Compile for the build machine's CPU (-march=native)" OFF)
option(SEDROCK_FUZZ "Build only the DEM and voxel libraries and the libFuzzer harnesses (clang; scripts/fuzz.sh)" OFF)
if(SEDROCK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SEDROCK_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra)
if(SEDROCK_NATIVE)
  add_compile_options(-march=native)
endif()

# Debian's OpenVDB ships its Find module here (known trap).
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Eigen: ask for its config file, CGAL's module would shadow it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sedrock/version.hpp @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/sedrock/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sedrock)

add_subdirectory(dem)
if(SEDROCK_FUZZ)
  # The voxel library is needed by one harness (diagenesis options, for its clay checks) and is
  # built without instrumentation: compiling OpenVDB and CGAL code with ASan and coverage would
  # double the fuzz build for code no harness explores.
  get_directory_property(sedrock_fuzz_opts COMPILE_OPTIONS)
  set_directory_properties(PROPERTIES COMPILE_OPTIONS "-O2")
  add_subdirectory(voxel)
  set_directory_properties(PROPERTIES COMPILE_OPTIONS "${sedrock_fuzz_opts}")
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(analysis)
add_subdirectory(voxel)
add_subdirectory(stages)
if(SEDROCK_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SEDROCK_BUILD_BENCH AND SEDROCK_BUILD_APPS)
  add_subdirectory(bench)
endif()
if(SEDROCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): the package registers its pytest tier.
# An extension built with ASan cannot be loaded by an uninstrumented python3: no module there.
# It links sedrock::stages; its tests compare it with the apps: it needs SEDROCK_BUILD_APPS.
if(SEDROCK_BUILD_PYTHON AND SEDROCK_BUILD_APPS AND NOT CMAKE_BUILD_TYPE STREQUAL "Asan")
  add_subdirectory(python)
endif()

# Exported package config: find_package(sedrock) in a user's project.
include(CMakePackageConfigHelpers)
install(EXPORT sedrockTargets NAMESPACE sedrock:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sedrock)
configure_package_config_file(cmake/sedrockConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sedrockConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sedrock)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sedrockConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sedrockConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/sedrockConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sedrock)
