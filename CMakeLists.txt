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
option(REULEAUX_BUILD_FUZZERS
       "Build the libFuzzer targets in fuzz/ (clang; the library gets -fsanitize=fuzzer-no-link)"
       OFF)
set(REULEAUX_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding robots/ with the real robot descriptions used by tests and benchmarks")

include(cmake/ReuleauxWarnings.cmake)
include(GNUInstallDirs)
# Installed programs find the installed library next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Qhull REQUIRED)
enable_language(C)  # FindHDF5 probes the C compiler
find_package(HDF5 REQUIRED COMPONENTS C)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(Libdeflate REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(REULEAUX_ENABLE_CLANG_TIDY)
  find_program(CLANG_TIDY_EXE NAMES clang-tidy REQUIRED)
  set(CMAKE_CXX_CLANG_TIDY ${CLANG_TIDY_EXE})
endif()

# The library, one target per layer. Each layer links only the layers below it, and shared
# libraries are linked with --no-undefined, so a call that runs the wrong way fails to link:
#   core (std + Eigen) <- robot (kinematics, solvers, collision) <- io (file formats)
#                                                                <- analysis (maps, placement)
#   io + analysis <- pipeline (what the command line, Python and the viewer call) <- cli
# reuleaux::reuleaux is all of them.
function(reuleaux_add_layer layer)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  add_library(reuleaux_${layer} ${sources})
  add_library(reuleaux::${layer} ALIAS reuleaux_${layer})
  target_compile_features(reuleaux_${layer} PUBLIC cxx_std_20)
  target_include_directories(reuleaux_${layer} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(reuleaux_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                     EXPORT_NAME ${layer})
  if(BUILD_SHARED_LIBS AND NOT REULEAUX_SANITIZERS)
    target_link_options(reuleaux_${layer} PRIVATE LINKER:--no-undefined)
  endif()
  reuleaux_target_warnings(reuleaux_${layer})
  reuleaux_target_sanitizers(reuleaux_${layer})
  if(REULEAUX_BUILD_FUZZERS)
    # Coverage instrumentation only: the layers still link into the CLI and the tests.
    target_compile_options(reuleaux_${layer} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()
if(REULEAUX_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "REULEAUX_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()

reuleaux_add_layer(core)
target_link_libraries(reuleaux_core PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)

reuleaux_add_layer(robot)
target_link_libraries(reuleaux_robot PUBLIC reuleaux_core
                      PRIVATE Threads::Threads ${CMAKE_DL_LIBS} fcl Qhull::qhull_r)

reuleaux_add_layer(io)
target_link_libraries(reuleaux_io PUBLIC reuleaux_robot
                      PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge tinyxml2::tinyxml2
                              assimp::assimp yaml-cpp)
# HDF5 by its library paths, so that installed static builds need no HDF5 target downstream.
target_include_directories(reuleaux_io SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(reuleaux_io PRIVATE ${HDF5_C_DEFINITIONS})
target_link_libraries(reuleaux_io PRIVATE ${HDF5_C_LIBRARIES})
# libdeflate: compressed datasets are deflated chunk by chunk on every core (in zlib's format,
# which HDF5's deflate filter reads), then written as they are. By its path, as HDF5.
target_include_directories(reuleaux_io SYSTEM PRIVATE ${Libdeflate_INCLUDE_DIR})
target_link_libraries(reuleaux_io PRIVATE ${Libdeflate_LIBRARY})

reuleaux_add_layer(analysis)
target_link_libraries(reuleaux_analysis PUBLIC reuleaux_robot PRIVATE Threads::Threads)

reuleaux_add_layer(pipeline)
target_link_libraries(reuleaux_pipeline PUBLIC reuleaux_io reuleaux_analysis
                      PRIVATE nlohmann_json::nlohmann_json)

# Pictures (map slices, D histograms, placement top views) drawn with cairo as PNG or SVG.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
reuleaux_add_layer(plot)
target_link_libraries(reuleaux_plot PUBLIC reuleaux_io PRIVATE PkgConfig::CAIRO)

set(REULEAUX_LAYERS reuleaux_core reuleaux_robot reuleaux_io reuleaux_analysis reuleaux_pipeline
                    reuleaux_plot)
add_library(reuleaux INTERFACE)
add_library(reuleaux::reuleaux ALIAS reuleaux)
target_link_libraries(reuleaux INTERFACE ${REULEAUX_LAYERS})

# The command-line tool: its subcommands as a static library (unit-tested), and main().
file(GLOB REULEAUX_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
list(FILTER REULEAUX_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(reuleaux_cli_lib STATIC ${REULEAUX_CLI_SOURCES})
target_link_libraries(reuleaux_cli_lib PUBLIC reuleaux::pipeline reuleaux::plot CLI11::CLI11
                      nlohmann_json::nlohmann_json)
reuleaux_target_warnings(reuleaux_cli_lib)
reuleaux_target_sanitizers(reuleaux_cli_lib)
add_executable(reuleaux_cli ${PROJECT_SOURCE_DIR}/src/cli/main.cpp)
set_target_properties(reuleaux_cli PROPERTIES OUTPUT_NAME reuleaux)
target_link_libraries(reuleaux_cli PRIVATE reuleaux_cli_lib)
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
    PUBLIC reuleaux::pipeline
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

  target_link_libraries(reuleaux_cli_lib PUBLIC reuleaux_viewer)
  target_compile_definitions(reuleaux_cli_lib PRIVATE REULEAUX_HAVE_VIEWER
                             REULEAUX_VIEWER_BUILD_ASSETS="${REULEAUX_VIEWER_ASSETS}")
  add_dependencies(reuleaux_cli reuleaux_viewer_assets)
  install(DIRECTORY ${REULEAUX_VIEWER_ASSETS}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/reuleaux/viewer)
endif()
# ---- end of the web viewer ---------------------------------------------------------------------

# ---- MPI: map builds shared by the ranks of an MPI job (mpirun, srun) --------------------------
# Its own static library (src/mpi), linked by the command line only: no library layer sees MPI.
find_package(MPI QUIET COMPONENTS C)
option(REULEAUX_MPI "Share map builds between the ranks of an MPI job (Open MPI: libopenmpi-dev)"
       ${MPI_C_FOUND})
if(REULEAUX_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  file(GLOB REULEAUX_MPI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/mpi/*.cpp)
  add_library(reuleaux_mpi STATIC ${REULEAUX_MPI_SOURCES})
  target_link_libraries(reuleaux_mpi PUBLIC reuleaux::pipeline PRIVATE MPI::MPI_C Threads::Threads)
  # The C interface only, also from C++.
  target_compile_definitions(reuleaux_mpi PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  set_target_properties(reuleaux_mpi PROPERTIES POSITION_INDEPENDENT_CODE ON)
  reuleaux_target_warnings(reuleaux_mpi)
  reuleaux_target_sanitizers(reuleaux_mpi)
  target_link_libraries(reuleaux_cli_lib PUBLIC reuleaux_mpi)
  target_compile_definitions(reuleaux_cli_lib PRIVATE REULEAUX_HAVE_MPI)
  message(STATUS "MPI: enabled (${MPI_C_LIBRARY_VERSION_STRING})")
else()
  message(STATUS "MPI: off")
endif()
# ---- end of MPI --------------------------------------------------------------------------------

install(TARGETS reuleaux ${REULEAUX_LAYERS} EXPORT reuleauxTargets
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
# ---- Python module (import reuleaux; python/, REULEAUX_BUILD_PYTHON) ----
add_subdirectory(python)
# ---- end of the Python module ----
if(REULEAUX_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(REULEAUX_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(REULEAUX_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
