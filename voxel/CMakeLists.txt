# sedrock::voxel — OpenVDB grids: rasterize, power cells (CGAL), cement, clay, measures, images.
# (Owned by the voxel work; see docs/voxel.md.) OpenVDB is included by label_grid.cpp only, CGAL
# by power_cells.cpp only, FFTW by two_point.cpp only.
find_package(OpenVDB REQUIRED)
find_package(TBB REQUIRED)
find_package(CGAL REQUIRED)
find_package(TIFF REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
file(GLOB SEDROCK_VOXEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT SEDROCK_VOXEL_SOURCES)
  return()
endif()
add_library(sedrock_voxel ${SEDROCK_VOXEL_SOURCES})
add_library(sedrock::voxel ALIAS sedrock_voxel)
set_target_properties(sedrock_voxel PROPERTIES EXPORT_NAME voxel OUTPUT_NAME sedrock_voxel)
target_include_directories(sedrock_voxel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sedrock_voxel PUBLIC Eigen3::Eigen TBB::tbb OpenMP::OpenMP_CXX
  PRIVATE OpenVDB::openvdb CGAL::CGAL PkgConfig::FFTW TIFF::TIFF PNG::PNG)
target_compile_options(sedrock_voxel PRIVATE -O2)
# The transport kernels are memory-bound loops over the pore nodes (docs/transport.md). No FMA
# contraction: the flow step is compiled for several instruction sets (stokes_lbm.cpp), and every
# one of them gives the same bits.
set_source_files_properties(src/stokes_lbm.cpp src/conduction.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-ffp-contract=off")
install(TARGETS sedrock_voxel EXPORT sedrockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
