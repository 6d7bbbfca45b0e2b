# sedrock::stages: the stages the apps and the Python module run, as library calls — each stage's
# config reader, runner and summary (sediment, compact, diagenesis, flow, the compression test and
# its calibration's runs, the crack analysis, the chain's triaxial stage), the output-folder rules,
# and the pictures (cairo). No command line: the apps (apps/) parse theirs and call these.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)  # the pictures
file(GLOB SEDROCK_STAGES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sedrock_stages STATIC ${SEDROCK_STAGES_SOURCES})
add_library(sedrock::stages ALIAS sedrock_stages)
set_target_properties(sedrock_stages PROPERTIES EXPORT_NAME stages OUTPUT_NAME sedrock_stages)
target_include_directories(sedrock_stages PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sedrock_stages PUBLIC sedrock::dem sedrock::voxel sedrock::analysis tomlplusplus::tomlplusplus
                      nlohmann_json::nlohmann_json PRIVATE PkgConfig::CAIRO)
install(TARGETS sedrock_stages EXPORT sedrockTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
