add_executable(sedrock-compact main.cpp)
target_link_libraries(sedrock-compact PRIVATE sedrock_appcommon)
install(TARGETS sedrock-compact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
