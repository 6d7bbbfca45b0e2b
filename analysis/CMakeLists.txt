# sedrock::analysis — GSL-based fits and metrics (least squares, stress-strain, fractal, damage).
find_package(GSL REQUIRED)
file(GLOB SEDROCK_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sedrock_analysis ${SEDROCK_ANALYSIS_SOURCES})
add_library(sedrock::analysis ALIAS sedrock_analysis)
set_target_properties(sedrock_analysis PROPERTIES EXPORT_NAME analysis OUTPUT_NAME sedrock_analysis)
target_include_directories(sedrock_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sedrock_analysis PRIVATE GSL::gsl)
install(TARGETS sedrock_analysis EXPORT sedrockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
