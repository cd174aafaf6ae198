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

# collision analyse: the allowed-collision matrix of the bundled UR5-like arm.
reuleaux_cli_test(collision_analyse ARGS collision analyse ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf
                  --srdf ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.srdf --samples 300 --seed 3
                  -o ${CMAKE_CURRENT_BINARY_DIR}/ur5_like.acm.yaml
                  PASS "pairs disabled \\([0-9]+ from the SRDF, [0-9]+ adjacent.*written: .*ur5_like.acm.yaml")
reuleaux_cli_test(collision_analyse_missing_mesh ARGS collision analyse ${CLI_TEST_DATA}/bad/missing_mesh.urdf
                  -o ${CMAKE_CURRENT_BINARY_DIR}/never.acm.yaml
                  FAIL "missing_mesh.urdf: link '[^']+' collision: mesh file '[^']*nothing.stl' does not exist")
reuleaux_cli_test(collision_analyse_no_output ARGS collision analyse ${CLI_TEST_DATA}/planar_2r.urdf
                  FAIL "output")
