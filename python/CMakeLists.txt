# SPDX-License-Identifier: BSD-3-Clause
# The Python module `reuleaux` (pybind11 + numpy), built for the interpreter
# REULEAUX_PYTHON_EXECUTABLE into build/python, so that PYTHONPATH=build/python imports it, and
# installed into that interpreter's site directory under the installation prefix.

# Debian's interpreter has numpy (python3-numpy); another python3 on the PATH may not.
if(NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
set(PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "Same as Python_EXECUTABLE" FORCE)

find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(python_default OFF)
if(Python_FOUND AND pybind11_FOUND AND NOT REULEAUX_SANITIZERS)
  set(python_default ON)
endif()
option(REULEAUX_BUILD_PYTHON
       "Build the Python module (default: on when pybind11 is found, off in sanitizer builds)"
       ${python_default})
if(NOT REULEAUX_BUILD_PYTHON)
  message(STATUS "Python module: off")
  return()
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "REULEAUX_BUILD_PYTHON needs ${Python_EXECUTABLE} with its headers "
                      "(python3-dev) and pybind11 (pybind11-dev)")
endif()
message(STATUS "Python module: enabled for ${Python_EXECUTABLE} (${Python_VERSION})")

set(REULEAUX_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
file(GLOB REULEAUX_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(reuleaux_python MODULE NO_EXTRAS ${REULEAUX_PYTHON_SOURCES})
target_link_libraries(reuleaux_python PRIVATE reuleaux::pipeline)
target_compile_definitions(reuleaux_python PRIVATE REULEAUX_PYTHON_VERSION="${PROJECT_VERSION}")
set_target_properties(reuleaux_python PROPERTIES
  OUTPUT_NAME _reuleaux
  LIBRARY_OUTPUT_DIRECTORY ${REULEAUX_PYTHON_BUILD_DIR}/reuleaux)
reuleaux_target_warnings(reuleaux_python)

# The pure-Python part of the package, copied beside the extension.
file(GLOB REULEAUX_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reuleaux/*)
foreach(f ${REULEAUX_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${REULEAUX_PYTHON_BUILD_DIR}/reuleaux/${name} COPYONLY)
endforeach()

# The site directory: the interpreter's own when it lies under the prefix (e.g. /usr/local on
# Debian), else the standard lib/pythonX.Y/site-packages below the prefix.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); r = os.path.relpath(p, sys.argv[1]); print(r if not r.startswith('..') else sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '.', 'base': '.'}))"
    ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(NORMAL_PATH python_site)
set(REULEAUX_PYTHON_INSTALL_DIR ${python_site} CACHE PATH
    "Where the package is installed, relative to the installation prefix")
file(RELATIVE_PATH python_to_lib /${REULEAUX_PYTHON_INSTALL_DIR}/reuleaux /${CMAKE_INSTALL_LIBDIR})
set_target_properties(reuleaux_python PROPERTIES INSTALL_RPATH "$ORIGIN/${python_to_lib}")
install(TARGETS reuleaux_python LIBRARY DESTINATION ${REULEAUX_PYTHON_INSTALL_DIR}/reuleaux)
install(FILES ${REULEAUX_PYTHON_FILES} DESTINATION ${REULEAUX_PYTHON_INSTALL_DIR}/reuleaux)

if(REULEAUX_BUILD_TESTS)
  # The pytest suite, one CTest test per file, on the shared robots and against the CLI binary.
  file(GLOB REULEAUX_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${REULEAUX_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${REULEAUX_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1;REULEAUX_CLI=$<TARGET_FILE:reuleaux_cli>;REULEAUX_SHARED_DIR=${REULEAUX_SHARED_DIR};REULEAUX_DATA_DIR=${PROJECT_SOURCE_DIR}/data;REULEAUX_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/tests/data")
  endforeach()
  # The example script draws its figure from a coarse map of the shared UR5.
  if(EXISTS ${REULEAUX_SHARED_DIR}/robots/ur5/ur5.urdf)
    add_test(NAME python.example_map_and_placement
             COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/map_and_placement.py
                     ${REULEAUX_SHARED_DIR}/robots/ur5/ur5.urdf --base base_link --tip tool0
                     --resolution 0.25 -o ${CMAKE_CURRENT_BINARY_DIR}/map_and_placement.png)
    set_tests_properties(python.example_map_and_placement PROPERTIES
      ENVIRONMENT "PYTHONPATH=${REULEAUX_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1"
      PASS_REGULAR_EXPRESSION "wrote .*map_and_placement.png")
  endif()
  reuleaux_tests_use_build_cache()
endif()
