# sedrock-diagenesis (issue 3) and the Fig. 8 demonstration.
add_executable(sedrock-diagenesis main.cpp)
target_link_libraries(sedrock-diagenesis PRIVATE sedrock_appcommon)
install(TARGETS sedrock-diagenesis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_executable(sedrock-fig8-demo fig8_demo.cpp)
target_link_libraries(sedrock-fig8-demo PRIVATE sedrock_appcommon)
install(TARGETS sedrock-fig8-demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
