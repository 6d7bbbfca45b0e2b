# sedrock-reconstruct: the whole chain in one run (sedrock::stages' stages, the triaxial one too).
add_executable(sedrock-reconstruct main.cpp)
target_link_libraries(sedrock-reconstruct PRIVATE sedrock_appcommon)
install(TARGETS sedrock-reconstruct RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
