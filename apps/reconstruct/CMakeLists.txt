add_executable(sedrock-reconstruct main.cpp stage_triaxial.cpp)
# The triaxial stage runs sedrock-biaxial's compression test (apps/biaxial, run.hpp) on the rock.
target_include_directories(sedrock-reconstruct PRIVATE ${PROJECT_SOURCE_DIR}/apps/biaxial)
target_link_libraries(sedrock-reconstruct PRIVATE sedrock_biaxial_run)
install(TARGETS sedrock-reconstruct RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
