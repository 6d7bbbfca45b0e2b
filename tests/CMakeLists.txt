# GoogleTest suites in three tiers, each registered per test with ctest and labelled:
#   unit          small pure pieces
#   verification  closed-form physics (restitution, free fall, rest on a wall, known fractals)
#   golden        the paper's numbers at a CI scale
find_package(GTest REQUIRED)
include(GoogleTest)

# Timeouts (s). A sanitizer build (CMAKE_BUILD_TYPE=Asan, scripts/test-sanitizers.sh) runs the
# DEM loops 10-20 times slower (UBSan's checks stop vectorization), so its timeouts are 4x.
if(CMAKE_BUILD_TYPE STREQUAL "Asan")
  set(SEDROCK_TIMEOUT_SCALE 4)
else()
  set(SEDROCK_TIMEOUT_SCALE 1)
endif()
foreach(t 300 600 900)
  math(EXPR SEDROCK_T${t} "${t} * ${SEDROCK_TIMEOUT_SCALE}")
endforeach()

# sedrock_add_test(NAME name LABEL tier SOURCES a.cpp ... LIBS lib ...
#                  [SPLIT_LABEL tier2 SPLIT_FILTER "Suite.Test:Other.*"])
# With SPLIT_FILTER (a gtest filter of positive patterns only), the tests it matches get
# SPLIT_LABEL and all the others LABEL: one executable, every test registered once.
function(sedrock_add_test)
  cmake_parse_arguments(T "" "NAME;LABEL;TIMEOUT;SPLIT_LABEL;SPLIT_FILTER" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE SEDROCK_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT ${SEDROCK_T600})
  endif()
  if(T_SPLIT_FILTER)
    if(NOT T_SPLIT_LABEL)
      message(FATAL_ERROR "sedrock_add_test(${T_NAME}): SPLIT_FILTER needs SPLIT_LABEL")
    endif()
    gtest_discover_tests(${T_NAME} TEST_FILTER "-${T_SPLIT_FILTER}"
                         PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} DISCOVERY_TIMEOUT 60)
    gtest_discover_tests(${T_NAME} TEST_FILTER "${T_SPLIT_FILTER}" TEST_SUFFIX ""
                         PROPERTIES LABELS ${T_SPLIT_LABEL} TIMEOUT ${T_TIMEOUT} DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${T_NAME} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(dem)
add_subdirectory(voxel)
add_subdirectory(analysis)
if(SEDROCK_BUILD_APPS)
  add_subdirectory(golden)
  add_subdirectory(apps)
endif()
# The code-size rule of ARCHITECTURE.md ("Size"): no function of the libraries and apps over about
# 120 lines (the check allows 125). Python 3 only, no build outputs.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME CodeSize.FunctionLength
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-function-length.py ${PROJECT_SOURCE_DIR} --limit 125)
  set_tests_properties(CodeSize.FunctionLength PROPERTIES LABELS unit TIMEOUT 120)
endif()
