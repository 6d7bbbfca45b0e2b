# sedrock-flow (transport: permeability and formation factor; docs/transport.md).
add_executable(sedrock-flow main.cpp)
target_link_libraries(sedrock-flow PRIVATE sedrock_appcommon)
install(TARGETS sedrock-flow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
