add_executable(sedrock-bench bench_main.cpp)
target_link_libraries(sedrock-bench PRIVATE sedrock_appcommon)
target_compile_definitions(sedrock-bench PRIVATE SEDROCK_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS sedrock-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
