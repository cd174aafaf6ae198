# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.20)
project(reuleaux VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(REULEAUX_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(REULEAUX_TOP_LEVEL ON)
endif()

option(REULEAUX_BUILD_TESTS "Build the test suite" ${REULEAUX_TOP_LEVEL})
option(BUILD_SHARED_LIBS "Build the reuleaux library as a shared library" ON)
option(REULEAUX_BUILD_EXAMPLES "Build the examples in examples/" ${REULEAUX_TOP_LEVEL})
option(REULEAUX_BUILD_BENCHMARKS "Build the benchmarks in bench/" OFF)
option(REULEAUX_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(REULEAUX_SANITIZERS "" CACHE STRING "Sanitizers to build with, e.g. address;undefined")
option(REULEAUX_ENABLE_CLANG_TIDY "Run clang-tidy while compiling" OFF)
set(REULEAUX_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding robots/ with the real robot descriptions used by tests and benchmarks")

include(cmake/ReuleauxWarnings.cmake)
include(GNUInstallDirs)
# Installed programs find the installed library next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Qhull REQUIRED)
enable_language(C)  # FindHDF5 probes the C compiler
find_package(HDF5 REQUIRED COMPONENTS C)

if(REULEAUX_ENABLE_CLANG_TIDY)
  find_program(CLANG_TIDY_EXE NAMES clang-tidy REQUIRED)
  set(CMAKE_CXX_CLANG_TIDY ${CLANG_TIDY_EXE})
endif()

# The library: core (std + Eigen), robot (kinematics, solvers), io (file formats).
file(GLOB_RECURSE REULEAUX_LIB_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/core/*.cpp
     ${PROJECT_SOURCE_DIR}/src/robot/*.cpp
     ${PROJECT_SOURCE_DIR}/src/io/*.cpp
     ${PROJECT_SOURCE_DIR}/src/analysis/*.cpp)
add_library(reuleaux ${REULEAUX_LIB_SOURCES})
add_library(reuleaux::reuleaux ALIAS reuleaux)
target_compile_features(reuleaux PUBLIC cxx_std_20)
target_include_directories(reuleaux PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(reuleaux
  PUBLIC Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2 Threads::Threads ${CMAKE_DL_LIBS}
          fcl assimp::assimp yaml-cpp Qhull::qhull_r)
# HDF5 by its library paths, so that installed static builds need no HDF5 target downstream.
target_include_directories(reuleaux SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(reuleaux PRIVATE ${HDF5_C_DEFINITIONS})
target_link_libraries(reuleaux PRIVATE ${HDF5_C_LIBRARIES})
set_target_properties(reuleaux PROPERTIES POSITION_INDEPENDENT_CODE ON)
reuleaux_target_warnings(reuleaux)
reuleaux_target_sanitizers(reuleaux)

# The command-line tool.
file(GLOB REULEAUX_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(reuleaux_cli ${REULEAUX_CLI_SOURCES})
set_target_properties(reuleaux_cli PROPERTIES OUTPUT_NAME reuleaux)
target_link_libraries(reuleaux_cli PRIVATE reuleaux::reuleaux CLI11::CLI11)
reuleaux_target_warnings(reuleaux_cli)
reuleaux_target_sanitizers(reuleaux_cli)

# ---- Web viewer (reuleaux view) ----------------------------------------------------------------
# The server (src/viewer, its own static library) and the browser front end (viewer/, bundled by
# esbuild from viewer/node_modules, which scripts/install-deps.sh fills with `npm ci`).
option(REULEAUX_BUILD_VIEWER "Build the web viewer (reuleaux view) when its dependencies are present" ON)
set(REULEAUX_VIEWER_ENABLED OFF)
if(REULEAUX_BUILD_VIEWER)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(CPPHTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
  endif()
  find_package(nlohmann_json 3 QUIET)
  find_program(REULEAUX_NODE node)
  set(REULEAUX_ESBUILD ${PROJECT_SOURCE_DIR}/viewer/node_modules/.bin/esbuild)
  set(viewer_missing "")
  if(NOT CPPHTTPLIB_FOUND)
    list(APPEND viewer_missing "cpp-httplib (libcpp-httplib-dev)")
  endif()
  if(NOT nlohmann_json_FOUND)
    list(APPEND viewer_missing "nlohmann-json (nlohmann-json3-dev)")
  endif()
  if(NOT REULEAUX_NODE)
    list(APPEND viewer_missing "node (nodejs)")
  endif()
  if(NOT EXISTS ${REULEAUX_ESBUILD})
    list(APPEND viewer_missing "viewer/node_modules (run scripts/install-deps.sh or `npm ci` in viewer/)")
  endif()
  if(viewer_missing)
    string(REPLACE ";" ", " viewer_missing "${viewer_missing}")
    message(STATUS "Viewer: skipped, missing ${viewer_missing}")
  else()
    set(REULEAUX_VIEWER_ENABLED ON)
    message(STATUS "Viewer: enabled")
  endif()
endif()

if(REULEAUX_VIEWER_ENABLED)
  file(GLOB REULEAUX_VIEWER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/viewer/*.cpp)
  add_library(reuleaux_viewer STATIC ${REULEAUX_VIEWER_SOURCES})
  target_include_directories(reuleaux_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(reuleaux_viewer
    PUBLIC reuleaux::reuleaux
    PRIVATE PkgConfig::CPPHTTPLIB nlohmann_json::nlohmann_json tinyxml2::tinyxml2 Threads::Threads)
  set_target_properties(reuleaux_viewer PROPERTIES POSITION_INDEPENDENT_CODE ON)
  reuleaux_target_warnings(reuleaux_viewer)
  reuleaux_target_sanitizers(reuleaux_viewer)

  # The front end: one script and one style sheet, with index.html, in build/viewer.
  set(REULEAUX_VIEWER_ASSETS ${PROJECT_BINARY_DIR}/viewer)
  file(GLOB REULEAUX_VIEWER_JS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/src/*.js)
  add_custom_command(
    OUTPUT ${REULEAUX_VIEWER_ASSETS}/assets/viewer.js ${REULEAUX_VIEWER_ASSETS}/assets/viewer.css
           ${REULEAUX_VIEWER_ASSETS}/index.html
    COMMAND ${REULEAUX_ESBUILD} ${PROJECT_SOURCE_DIR}/viewer/src/main.js --bundle --format=iife
            --minify --target=es2020 --log-level=warning
            --outfile=${REULEAUX_VIEWER_ASSETS}/assets/viewer.js
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/viewer/src/viewer.css
            ${REULEAUX_VIEWER_ASSETS}/assets/viewer.css
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/viewer/src/index.html
            ${REULEAUX_VIEWER_ASSETS}/index.html
    DEPENDS ${REULEAUX_VIEWER_JS} ${PROJECT_SOURCE_DIR}/viewer/src/viewer.css
            ${PROJECT_SOURCE_DIR}/viewer/src/index.html ${PROJECT_SOURCE_DIR}/viewer/package-lock.json
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/viewer
    COMMENT "Bundling the viewer with esbuild"
    VERBATIM)
  add_custom_target(reuleaux_viewer_assets ALL DEPENDS ${REULEAUX_VIEWER_ASSETS}/assets/viewer.js)

  target_link_libraries(reuleaux_cli PRIVATE reuleaux_viewer)
  target_compile_definitions(reuleaux_cli PRIVATE REULEAUX_HAVE_VIEWER
                             REULEAUX_VIEWER_BUILD_ASSETS="${REULEAUX_VIEWER_ASSETS}")
  add_dependencies(reuleaux_cli reuleaux_viewer_assets)
  install(DIRECTORY ${REULEAUX_VIEWER_ASSETS}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/reuleaux/viewer)
endif()
# ---- end of the web viewer ---------------------------------------------------------------------

install(TARGETS reuleaux EXPORT reuleauxTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS reuleaux_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/reuleaux DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT reuleauxTargets NAMESPACE reuleaux::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/reuleaux)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/reuleauxConfig.cmake.in
  ${PROJECT_BINARY_DIR}/reuleauxConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/reuleaux)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/reuleauxConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/reuleauxConfig.cmake
              ${PROJECT_BINARY_DIR}/reuleauxConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/reuleaux)

if(REULEAUX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REULEAUX_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(REULEAUX_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
