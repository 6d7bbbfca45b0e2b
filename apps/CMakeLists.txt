# One small executable per experiment: its command line around a stage of sedrock::stages.
# apps/common holds what only a command line needs: the option parsing rules (cli_options), the
# apps' command lines whose flags are also config keys (command_lines), and the entry and exit
# every app shares (run_app, the OpenMP wait setting).
find_package(CLI11 REQUIRED)
add_library(sedrock_appcommon STATIC ${CMAKE_CURRENT_SOURCE_DIR}/common/cli_options.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/common/command_lines.cpp ${CMAKE_CURRENT_SOURCE_DIR}/common/omp_wait_policy.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/common/run_app.cpp)
target_include_directories(sedrock_appcommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(sedrock_appcommon PUBLIC sedrock::stages CLI11::CLI11)

# Each app folder with a CMakeLists.txt adds its own executable(s).
file(GLOB SEDROCK_APP_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${SEDROCK_APP_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
