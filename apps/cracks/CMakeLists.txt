# sedrock-cracks (issue 7): fractal dimension and damage of a micro-crack record (sedrock::stages'
# run_cracks).
add_executable(sedrock-cracks main.cpp)
target_link_libraries(sedrock-cracks PRIVATE sedrock_appcommon)
install(TARGETS sedrock-cracks RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
