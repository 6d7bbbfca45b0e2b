# sedrock::dem — 2D disks and 3D spheres: contacts, walls, servo, integrator, neighbour search,
# generation, protocols, pack/VTK/checkpoint I/O. Depends only on Eigen and OpenMP.
file(GLOB SEDROCK_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sedrock_dem ${SEDROCK_DEM_SOURCES})
add_library(sedrock::dem ALIAS sedrock_dem)
set_target_properties(sedrock_dem PROPERTIES EXPORT_NAME dem OUTPUT_NAME sedrock_dem)
target_include_directories(sedrock_dem PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sedrock_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
# -ffp-contract=off: no fused multiply-adds, so that the vector loops (contact_batch.cpp) and a
# -march=native build give the baseline build's bits.
target_compile_options(sedrock_dem PRIVATE -O3 -fno-math-errno -ffp-contract=off)
install(TARGETS sedrock_dem EXPORT sedrockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
