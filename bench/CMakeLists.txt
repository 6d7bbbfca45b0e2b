# Benchmarks (throughput, not timed tests). Each bench subfolder adds its executable(s).
file(GLOB SEDROCK_BENCH_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${SEDROCK_BENCH_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
