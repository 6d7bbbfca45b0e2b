# sedrock-cracks (issue 7): fractal dimension and damage of a micro-crack record. The analysis
# (sedrock_cracks_run) is a library the app and the Python module link.
add_library(sedrock_cracks_run STATIC run_cracks.cpp crack_analysis.cpp figures.cpp)
target_include_directories(sedrock_cracks_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sedrock_cracks_run PUBLIC sedrock_appcommon sedrock::analysis)
add_executable(sedrock-cracks main.cpp)
target_link_libraries(sedrock-cracks PRIVATE sedrock_cracks_run)
install(TARGETS sedrock-cracks RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
