# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of the reuleaux binary: exit codes, output and messages.
set(CLI_TEST_DATA ${PROJECT_SOURCE_DIR}/tests/data)

function(reuleaux_cli_test name)
  cmake_parse_arguments(T "" "PASS;FAIL" "ARGS" ${ARGN})
  add_test(NAME cli.${name} COMMAND $<TARGET_FILE:reuleaux_cli> ${T_ARGS})
  if(T_PASS)
    set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${T_PASS}")
  endif()
  if(T_FAIL)
    # A failing command must exit non-zero and say why.
    set_tests_properties(cli.${name} PROPERTIES WILL_FAIL TRUE)
    add_test(NAME cli.${name}.message
             COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:reuleaux_cli> "-DARGS=${T_ARGS}"
                     "-DEXPECT=${T_FAIL}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  endif()
endfunction()

reuleaux_cli_test(info_planar ARGS info ${CLI_TEST_DATA}/planar_2r.urdf
                  PASS "chain: +base_link -> tip \\(2 DOF")
reuleaux_cli_test(info_missing_file ARGS info ${CLI_TEST_DATA}/does_not_exist.urdf
                  FAIL "does_not_exist.urdf: robot description file does not exist")
reuleaux_cli_test(info_unknown_link ARGS info ${CLI_TEST_DATA}/planar_2r.urdf --tip nowhere
                  FAIL "no link named 'nowhere'")
reuleaux_cli_test(info_malformed ARGS info ${CLI_TEST_DATA}/bad/malformed.urdf
                  FAIL "malformed.urdf: malformed XML at line")
reuleaux_cli_test(info_no_limits ARGS info ${CLI_TEST_DATA}/bad/revolute_no_limit.urdf
                  FAIL "revolute_no_limit.urdf: joint '[^']+' \\(line [0-9]+\\) is revolute but has no <limit>")
reuleaux_cli_test(info_missing_mesh ARGS info ${CLI_TEST_DATA}/bad/missing_mesh.urdf
                  FAIL "missing_mesh.urdf: link '[^']+' collision: mesh file '[^']*nothing.stl' does not exist")
reuleaux_cli_test(info_bad_option ARGS info ${CLI_TEST_DATA}/planar_2r.urdf --tool 1 2
                  FAIL "tool")

# --- reuleaux map -------------------------------------------------------------------------
# A small map of the closed-form test positioner, written before the map tests run.
add_executable(reuleaux_make_test_map make_test_map.cpp ${PROJECT_SOURCE_DIR}/tests/support/positioner.cpp)
target_include_directories(reuleaux_make_test_map PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(reuleaux_make_test_map PRIVATE reuleaux::reuleaux)
reuleaux_target_warnings(reuleaux_make_test_map)
reuleaux_target_sanitizers(reuleaux_make_test_map)
set(MAP_DIR ${CMAKE_CURRENT_BINARY_DIR}/maps)
file(MAKE_DIRECTORY ${MAP_DIR})
set(TEST_MAP ${MAP_DIR}/positioner_r0.2_reachability.h5)
add_test(NAME cli.map_fixture COMMAND reuleaux_make_test_map ${TEST_MAP})
set_tests_properties(cli.map_fixture PROPERTIES FIXTURES_SETUP test_map)
file(WRITE ${MAP_DIR}/junk.h5 "this is not an HDF5 file")

function(reuleaux_map_test name)
  reuleaux_cli_test(${name} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED test_map)
  if(TEST cli.${name}.message)
    set_tests_properties(cli.${name}.message PROPERTIES FIXTURES_REQUIRED test_map)
  endif()
endfunction()

reuleaux_map_test(map_info ARGS map info ${TEST_MAP}
                  PASS "kind: +reachability map.*spheres: +[0-9]+ with reachable poses.*blue")
reuleaux_map_test(map_export_csv ARGS map export ${TEST_MAP} --format csv -o ${MAP_DIR}/spheres.csv
                  PASS "wrote .*spheres.csv \\([0-9]+ spheres\\)")
reuleaux_map_test(map_export_ply ARGS map export ${TEST_MAP} --format ply -o ${MAP_DIR}/spheres.ply
                  PASS "spheres.ply")
reuleaux_map_test(map_export_json ARGS map export ${TEST_MAP} --format json --poses
                  -o ${MAP_DIR}/poses.json PASS "poses.json \\([0-9]+ poses\\)")
reuleaux_map_test(map_inverse ARGS map inverse ${TEST_MAP} -o ${MAP_DIR}/positioner_inv.h5
                  PASS "wrote .*positioner_inv.h5: [0-9]+ spheres")
reuleaux_map_test(map_capability ARGS map capability ${TEST_MAP} -o ${MAP_DIR}/positioner_cap.h5
                  PASS "wrote .*positioner_cap.h5: [0-9]+ shapes")
# Inside the positioner's shell (0.2 .. 0.8 m) every sampled pose is reachable; far out none is.
reuleaux_map_test(map_query_inside ARGS map query ${TEST_MAP} --pose 0.45 0 0 0 0 0 1
                  PASS "D: +100%.*prediction: +reachable")
reuleaux_map_test(map_query_outside ARGS map query ${TEST_MAP} --pose 2 0 0 0 0 0 1
                  PASS "prediction: +unreachable")
reuleaux_map_test(map_info_junk ARGS map info ${MAP_DIR}/junk.h5 FAIL "junk.h5: not an HDF5 file")
reuleaux_map_test(map_info_missing ARGS map info ${MAP_DIR}/missing.h5
                  FAIL "missing.h5: file does not exist")
reuleaux_map_test(map_inverse_unwritable ARGS map inverse ${TEST_MAP} -o ${MAP_DIR}/no/such/dir/x.h5
                  FAIL "x.h5: cannot create the file")
reuleaux_map_test(map_export_bad_format ARGS map export ${TEST_MAP} --format xml -o ${MAP_DIR}/x
                  FAIL "format")
reuleaux_cli_test(map_create_zero_resolution
                  ARGS map create ${CLI_TEST_DATA}/planar_2r.urdf --resolution 0 -o ${MAP_DIR}/x.h5
                  FAIL "voxel resolution must be > 0, got 0")
reuleaux_cli_test(map_create_negative_resolution
                  ARGS map create ${CLI_TEST_DATA}/planar_2r.urdf --resolution -0.05 -o ${MAP_DIR}/x.h5
                  FAIL "voxel resolution must be > 0, got -0.05")
reuleaux_cli_test(map_create_too_fine
                  ARGS map create ${CLI_TEST_DATA}/planar_2r.urdf --resolution 0.0001 -o ${MAP_DIR}/x.h5
                  FAIL "estimated to need .* GiB \\(limit 8 GiB\\)")
reuleaux_cli_test(map_create_unwritable
                  ARGS map create ${CLI_TEST_DATA}/planar_2r.urdf -o ${MAP_DIR}/no/such/dir/x.h5
                  FAIL "x.h5: cannot create the file")
reuleaux_cli_test(map_create_bad_samples
                  ARGS map create ${CLI_TEST_DATA}/planar_2r.urdf --samples fib:3 -o ${MAP_DIR}/x.h5
                  FAIL "unknown sampling 'fib:3'")

# Building needs the robot's IK solver; until the solver families are in the build these report
# as skipped.
reuleaux_cli_test(map_create_ur5_like
                  ARGS map create ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf
                       --resolution 0.2 --radius 0.8 --no-collision -o ${MAP_DIR}/ur5_like.h5
                  PASS "wrote .*ur5_like.h5: [0-9]+ spheres")
set_tests_properties(cli.map_create_ur5_like PROPERTIES SKIP_REGULAR_EXPRESSION "not part of this build")
add_test(NAME cli.map_interrupt_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_resume.sh $<TARGET_FILE:reuleaux_cli>
                 ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf ${MAP_DIR}/resume)
set_tests_properties(cli.map_interrupt_resume PROPERTIES SKIP_RETURN_CODE 77)
