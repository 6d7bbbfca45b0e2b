add_executable(sedrock-bench bench_main.cpp)
target_link_libraries(sedrock-bench PRIVATE sedrock_appcommon)
target_compile_definitions(sedrock-bench PRIVATE SEDROCK_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS sedrock-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The tables of docs/contact-laws.md (Chung & Ooi's tests for the Hertz-Mindlin law).
add_executable(sedrock-hertz-tables hertz_tables.cpp)
target_link_libraries(sedrock-hertz-tables PRIVATE sedrock::dem)
