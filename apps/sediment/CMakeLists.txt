add_executable(sedrock-sediment main.cpp)
target_link_libraries(sedrock-sediment PRIVATE sedrock_appcommon)
install(TARGETS sedrock-sediment RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
