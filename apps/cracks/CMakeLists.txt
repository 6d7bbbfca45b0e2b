# sedrock-cracks (issue 7): fractal dimension and damage of a micro-crack record.
add_executable(sedrock-cracks main.cpp crack_analysis.cpp figures.cpp)
target_link_libraries(sedrock-cracks PRIVATE sedrock_appcommon sedrock::analysis)
install(TARGETS sedrock-cracks RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
