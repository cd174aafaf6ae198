# SPDX-License-Identifier: BSD-3-Clause
# The bad-input catalogue: every row of catalogue.txt runs the reuleaux binary on a hostile
# input and checks its exit code and a fragment of its message (run_case.cmake). Placeholders
# in the rows: @DATA@ tests/data, @BAD@ tests/data/bad, @OUT@ this build folder (generated
# files; the hostile maps come from make_bad_maps).
set(BAD_INPUT_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${BAD_INPUT_OUT})

find_package(HDF5 REQUIRED COMPONENTS C)
add_executable(reuleaux_make_bad_maps make_bad_maps.cpp)
target_include_directories(reuleaux_make_bad_maps SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(reuleaux_make_bad_maps PRIVATE ${HDF5_C_LIBRARIES})
reuleaux_target_warnings(reuleaux_make_bad_maps)
reuleaux_target_sanitizers(reuleaux_make_bad_maps)
add_test(NAME bad_input.make_maps COMMAND reuleaux_make_bad_maps ${BAD_INPUT_OUT})
set_tests_properties(bad_input.make_maps PROPERTIES FIXTURES_SETUP bad_maps)

set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/catalogue.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/catalogue.txt rows)
foreach(row IN LISTS rows)
  if(row MATCHES "^[ \t]*(#|$)")
    continue()
  endif()
  # name | exit code | expected fragment | arguments
  string(REGEX MATCH "^([^|]+)\\|([^|]+)\\|([^|]+)\\|(.*)$" matched "${row}")
  if(NOT matched)
    message(FATAL_ERROR "tests/bad_input/catalogue.txt: cannot read the row '${row}'")
  endif()
  string(STRIP "${CMAKE_MATCH_1}" name)
  string(STRIP "${CMAKE_MATCH_2}" code)
  string(STRIP "${CMAKE_MATCH_3}" expect)
  string(STRIP "${CMAKE_MATCH_4}" args)
  string(REPLACE "@DATA@" "${PROJECT_SOURCE_DIR}/tests/data" args "${args}")
  string(REPLACE "@BAD@" "${PROJECT_SOURCE_DIR}/tests/data/bad" args "${args}")
  string(REPLACE "@OUT@" "${BAD_INPUT_OUT}" args "${args}")
  separate_arguments(args UNIX_COMMAND "${args}")
  add_test(NAME bad_input.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:reuleaux_cli> "-DARGS=${args}"
                   -DEXIT=${code} "-DEXPECT=${expect}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(bad_input.${name} PROPERTIES TIMEOUT 180 FIXTURES_REQUIRED bad_maps)
endforeach()

# The inverse map of the union-map row, built by the tool itself (UR5 arm, coarse).
set(UR5 ${PROJECT_SOURCE_DIR}/tests/data/ur5_rounded_rpy.urdf)
add_test(NAME bad_input.make_irm
         COMMAND sh -c "$<TARGET_FILE:reuleaux_cli> map create ${UR5} --resolution 0.4 --samples fibonacci:16 --no-collision -o ${BAD_INPUT_OUT}/ur5.h5 && $<TARGET_FILE:reuleaux_cli> map inverse ${BAD_INPUT_OUT}/ur5.h5 -o ${BAD_INPUT_OUT}/ur5_inv.h5")
set_tests_properties(bad_input.make_irm PROPERTIES FIXTURES_SETUP bad_maps)
reuleaux_tests_use_build_cache()
