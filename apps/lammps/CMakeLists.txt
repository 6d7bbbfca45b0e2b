add_executable(sedrock-lammps main.cpp)
target_link_libraries(sedrock-lammps PRIVATE sedrock_appcommon)
install(TARGETS sedrock-lammps RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
