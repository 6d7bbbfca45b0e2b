# One small executable per experiment. apps/common holds config parsing, summaries, progress.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # the apps' pictures
file(GLOB SEDROCK_APPCOMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
if(NOT SEDROCK_APPCOMMON_SOURCES)
  return()
endif()
add_library(sedrock_appcommon STATIC ${SEDROCK_APPCOMMON_SOURCES})
target_include_directories(sedrock_appcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(sedrock_appcommon PUBLIC sedrock::dem sedrock::voxel tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json CLI11::CLI11
                      PRIVATE PkgConfig::CAIRO)

# Each app folder with a CMakeLists.txt adds its own executable(s).
file(GLOB SEDROCK_APP_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${SEDROCK_APP_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
