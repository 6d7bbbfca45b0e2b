# The Python package `sedrock` (pybind11): python/sedrock/__init__.py and the extension
# `sedrock._sedrock` built from python/src. Usable from the build tree
# (PYTHONPATH=build/python) and installed by `cmake --install` into SEDROCK_PYTHON_INSTALL_DIR.
# Debian's interpreter is preferred: its python3-numpy is the one the module needs, and another
# python3 earlier on PATH (pyenv, conda) has its own NumPy or none. -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(sedrock_python MODULE
  src/module.cpp src/bind_pack.cpp src/bind_labels.cpp src/bind_cracks.cpp src/bind_run.cpp)
# sedrock::stages: the stage runners and config readers the apps use (their one copy).
target_link_libraries(sedrock_python PRIVATE sedrock::stages)
set(SEDROCK_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/sedrock)
set_target_properties(sedrock_python PROPERTIES OUTPUT_NAME _sedrock
  LIBRARY_OUTPUT_DIRECTORY ${SEDROCK_PYTHON_BUILD_DIR})
# The pure-Python half beside the extension, copied whenever it changes (no re-configure needed).
add_custom_command(OUTPUT ${SEDROCK_PYTHON_BUILD_DIR}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/sedrock/__init__.py ${SEDROCK_PYTHON_BUILD_DIR}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sedrock/__init__.py)
add_custom_target(sedrock_python_init ALL DEPENDS ${SEDROCK_PYTHON_BUILD_DIR}/__init__.py)
add_dependencies(sedrock_python sedrock_python_init)

set(SEDROCK_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the package sedrock (relative to the prefix)")
# The installed extension finds sedrock's shared libraries relative to itself (any prefix).
file(RELATIVE_PATH sedrock_python_to_lib /prefix/${SEDROCK_PYTHON_INSTALL_DIR}/sedrock /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(sedrock_python PROPERTIES INSTALL_RPATH "$ORIGIN/${sedrock_python_to_lib}")
install(TARGETS sedrock_python LIBRARY DESTINATION ${SEDROCK_PYTHON_INSTALL_DIR}/sedrock)
install(FILES sedrock/__init__.py DESTINATION ${SEDROCK_PYTHON_INSTALL_DIR}/sedrock)

if(SEDROCK_BUILD_TESTS)
  # The pytest tier: round trips against the C++ readers, measures against closed forms, errors.
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS "unit;python" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SEDROCK_SOURCE_DIR=${PROJECT_SOURCE_DIR};SEDROCK_SEDIMENT_EXE=$<TARGET_FILE:sedrock-sediment>;SEDROCK_BIAXIAL_EXE=$<TARGET_FILE:sedrock-biaxial>;SEDROCK_CRACKS_EXE=$<TARGET_FILE:sedrock-cracks>;SEDROCK_RECONSTRUCT_EXE=$<TARGET_FILE:sedrock-reconstruct>")
  # The examples of examples/python end to end (a 2,000-grain sedimentation and compaction, its
  # cement, a synthetic crack record): their own tier, about half a minute.
  add_test(NAME python.examples
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_examples.sh ${PROJECT_BINARY_DIR}/python/examples-out
                   $<TARGET_FILE:make_synthetic_cracks>)
  set_tests_properties(python.examples PROPERTIES LABELS "examples;python" TIMEOUT 600 PROCESSORS 1
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHON=${Python3_EXECUTABLE}")
endif()
