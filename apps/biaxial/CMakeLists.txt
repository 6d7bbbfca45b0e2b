add_executable(sedrock-biaxial main.cpp options.cpp outputs.cpp)
target_link_libraries(sedrock-biaxial PRIVATE sedrock_appcommon sedrock::analysis)
install(TARGETS sedrock-biaxial RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
