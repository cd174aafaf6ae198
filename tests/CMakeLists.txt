# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE REULEAUX_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp)
# Stand-in IKFast solver libraries for the IKFast plugin tests (built below, not into the tests).
list(FILTER REULEAUX_TEST_SOURCES EXCLUDE REGEX "ikfast_test_solver\\.cpp$")
add_executable(reuleaux_tests ${REULEAUX_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/planar.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/positioner.cpp)
# The library's own sources for tests of internal algorithms (src/robot/mesh_interior.hpp).
target_include_directories(reuleaux_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(reuleaux_tests PRIVATE reuleaux::reuleaux yaml-cpp tinyxml2::tinyxml2 GTest::gtest GTest::gmock GTest::gtest_main)
# The URDF loader tests install their own console_bridge handler (urdfdom's logger).
target_link_libraries(reuleaux_tests PRIVATE console_bridge::console_bridge)
target_compile_definitions(reuleaux_tests PRIVATE
  REULEAUX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}")
# The map-file tests write original-layout files with the HDF5 C API, independently of our writer.
target_include_directories(reuleaux_tests SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(reuleaux_tests PRIVATE ${HDF5_C_LIBRARIES})
# zlib inflates the compressed chunks of our writer, independently of the deflate that wrote them.
find_package(ZLIB REQUIRED)
target_link_libraries(reuleaux_tests PRIVATE ZLIB::ZLIB)
reuleaux_target_warnings(reuleaux_tests)

# IKFast C API stand-ins: the IKFast 61 interface, the 0x1000004c interface (also with a wrong
# version string), and a library without ComputeIk.
foreach(variant v61 v4c mislabelled broken)
  set(target ikfast_test_solver_${variant})
  add_library(${target} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/robot/ikfast_test_solver.cpp)
  target_link_libraries(${target} PRIVATE Eigen3::Eigen)
  target_compile_features(${target} PRIVATE cxx_std_20)
  reuleaux_target_warnings(${target})
  reuleaux_target_sanitizers(${target})
  if(REULEAUX_SANITIZERS)
    # The library calls our solution list through its own declaration of the ikfast classes,
    # a type of another name with the same layout, as every IKFast library does: UBSan's
    # dynamic-type check would flag that by design.
    target_compile_options(${target} PRIVATE -fno-sanitize=vptr)
  endif()
  add_dependencies(reuleaux_tests ${target})
  string(TOUPPER ${variant} upper)
  target_compile_definitions(reuleaux_tests PRIVATE
    REULEAUX_IKFAST_TEST_SOLVER_${upper}="$<TARGET_FILE:${target}>")
endforeach()
target_compile_definitions(ikfast_test_solver_v4c PRIVATE REULEAUX_TEST_IKFAST_NEW_LAYOUT)
target_compile_definitions(ikfast_test_solver_mislabelled PRIVATE
  REULEAUX_TEST_IKFAST_NEW_LAYOUT REULEAUX_TEST_IKFAST_MISLABELLED)
target_compile_definitions(ikfast_test_solver_broken PRIVATE REULEAUX_TEST_IKFAST_NO_COMPUTE_IK)
reuleaux_target_sanitizers(reuleaux_tests)
gtest_discover_tests(reuleaux_tests DISCOVERY_TIMEOUT 60)

# Each layer includes only the layers below it.
add_test(NAME layering.includes_follow_the_layers
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

# The command-line tests keep the robots' automatic allowed-collision matrices (computed when no
# SRDF is given, see pipeline/acm_cache.hpp) in the build tree instead of the user's cache.
set(REULEAUX_TEST_CACHE_DIR ${PROJECT_BINARY_DIR}/test-cache)
function(reuleaux_tests_use_build_cache)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t ${tests})
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "REULEAUX_CACHE_DIR=${REULEAUX_TEST_CACHE_DIR}")
  endforeach()
endfunction()

add_subdirectory(cli)
add_subdirectory(mpi)
add_subdirectory(plot)
add_subdirectory(bad_input)
add_subdirectory(viewer)

# Allocation counting replaces the global operator new, so it lives in its own binary; the
# sanitizers replace it too, so it is built only without them.
if(NOT REULEAUX_SANITIZERS)
  file(GLOB REULEAUX_ALLOC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/alloc/*.cpp)
  add_executable(reuleaux_alloc_tests ${REULEAUX_ALLOC_TEST_SOURCES}
                 ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/support/planar.cpp)
  target_include_directories(reuleaux_alloc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(reuleaux_alloc_tests PRIVATE reuleaux::reuleaux GTest::gtest GTest::gtest_main)
  target_compile_definitions(reuleaux_alloc_tests PRIVATE
    REULEAUX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}")
  reuleaux_target_warnings(reuleaux_alloc_tests)
  gtest_discover_tests(reuleaux_alloc_tests DISCOVERY_TIMEOUT 60)
endif()
