# sedrock-biaxial (the compression test, sedrock::stages' run_compression) and sedrock-calibrate.
add_executable(sedrock-biaxial main.cpp)
target_link_libraries(sedrock-biaxial PRIVATE sedrock_appcommon)
install(TARGETS sedrock-biaxial RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_executable(sedrock-calibrate calibrate.cpp)
target_link_libraries(sedrock-calibrate PRIVATE sedrock_appcommon)
install(TARGETS sedrock-calibrate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
