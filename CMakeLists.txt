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
if(REULEAUX_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "REULEAUX_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage instrumentation only: the library still links into the CLI and the tests.
  target_compile_options(reuleaux PRIVATE -fsanitize=fuzzer-no-link)
endif()

# The command-line tool.
file(GLOB REULEAUX_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(reuleaux_cli ${REULEAUX_CLI_SOURCES})
set_target_properties(reuleaux_cli PROPERTIES OUTPUT_NAME reuleaux)
target_link_libraries(reuleaux_cli PRIVATE reuleaux::reuleaux CLI11::CLI11)
reuleaux_target_warnings(reuleaux_cli)
reuleaux_target_sanitizers(reuleaux_cli)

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
if(REULEAUX_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(REULEAUX_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
