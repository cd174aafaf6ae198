# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE REULEAUX_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/robot/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_executable(reuleaux_tests ${REULEAUX_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/planar.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/positioner.cpp)
target_include_directories(reuleaux_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(reuleaux_tests PRIVATE reuleaux::reuleaux GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(reuleaux_tests PRIVATE
  REULEAUX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}")
# The map-file tests write original-layout files with the HDF5 C API, independently of our writer.
target_include_directories(reuleaux_tests SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(reuleaux_tests PRIVATE ${HDF5_C_LIBRARIES})
reuleaux_target_warnings(reuleaux_tests)
reuleaux_target_sanitizers(reuleaux_tests)
gtest_discover_tests(reuleaux_tests DISCOVERY_TIMEOUT 60)

# The core layer must not depend on file formats, collision or parsing libraries.
add_test(NAME layering.core_includes_nothing_outside
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

add_subdirectory(cli)
