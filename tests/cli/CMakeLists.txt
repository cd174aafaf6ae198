# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of the reuleaux binary: exit codes, output and messages.
set(CLI_TEST_DATA ${PROJECT_SOURCE_DIR}/tests/data)

# reuleaux_cli_test(NAME ARGS ... [PASS regex [STDERR regex]] [FAIL regex] [EXIT code]
#                   [ENV NAME=VALUE ...])
# Every test checks the exit code and the output: PASS expects exit 0 (or EXIT) and matches
# standard output (and STDERR standard error), FAIL expects exit 1 (or EXIT) and matches standard
# error.
function(reuleaux_cli_test name)
  cmake_parse_arguments(T "" "PASS;FAIL;EXIT;STDERR" "ARGS;ENV" ${ARGN})
  set(check "")
  if(DEFINED T_PASS)
    set(exit 0)
    list(APPEND check "-DOUT=${T_PASS}")
    if(DEFINED T_STDERR)
      list(APPEND check "-DERR=${T_STDERR}")
    endif()
  elseif(DEFINED T_FAIL)
    set(exit 1)
    list(APPEND check "-DERR=${T_FAIL}")
  else()
    message(FATAL_ERROR "cli test ${name}: PASS or FAIL is required")
  endif()
  if(DEFINED T_EXIT)
    set(exit ${T_EXIT})
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:reuleaux_cli> "-DARGS=${T_ARGS}"
                   -DEXIT=${exit} ${check} "-DENV=${T_ENV}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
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
reuleaux_cli_test(info_negative_box ARGS info ${CLI_TEST_DATA}/bad/negative_box.urdf
                  FAIL "negative_box.urdf: link 'link1' collision \\(line [0-9]+\\): box size '-0.1 0.2 0.2' has a negative edge length")
reuleaux_cli_test(info_mimic_on_chain ARGS info ${CLI_TEST_DATA}/bad/mimic_chain.urdf
                  FAIL "joint 'joint2' on the chain from 'base_link' to 'tip' mimics joint 'joint1'")
reuleaux_cli_test(info_up_and_down_chain
                  ARGS info ${CLI_TEST_DATA}/bad/two_branches.urdf --base left_tip --tip right_tip
                  PASS "left_tip -> right_tip \\(4 DOF")
reuleaux_cli_test(info_srdf_group
                  ARGS info ${PROJECT_SOURCE_DIR}/data/robots/mobile_manipulator/mobile_manipulator.urdf
                       --srdf ${PROJECT_SOURCE_DIR}/data/robots/mobile_manipulator/mobile_manipulator.srdf
                       --group arm_with_torso
                  PASS "chain: +base_link -> arm_tool0 \\(7 DOF; SRDF group 'arm_with_torso'")
reuleaux_cli_test(info_unknown_group
                  ARGS info ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf
                       --srdf ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.srdf --group legs
                  FAIL "ur5_like.srdf: no planning group named 'legs'")
reuleaux_cli_test(info_bad_joint_value
                  ARGS info ${PROJECT_SOURCE_DIR}/data/robots/mobile_manipulator/mobile_manipulator.urdf
                       --base arm_base_link --tip arm_tool0 --joint torso_lift_joint=high
                  FAIL "--joint 'torso_lift_joint=high': value 'high' is not a number")
reuleaux_cli_test(info_package_path
                  ARGS info ${CLI_TEST_DATA}/package_mesh.urdf --package-path ${CLI_TEST_DATA}/packages
                  PASS "1 collision shape,")
reuleaux_cli_test(info_package_unresolved ARGS info ${CLI_TEST_DATA}/package_mesh.urdf
                  FAIL "package_mesh.urdf: link 'tetra_link' collision: mesh 'package://tetra_robot/meshes/tetra.stl' not found")
reuleaux_cli_test(info_ros_package_path ARGS info ${CLI_TEST_DATA}/package_mesh.urdf
                  ENV "ROS_PACKAGE_PATH=/nonexistent:${CLI_TEST_DATA}/packages"
                  PASS "1 collision shape")

# reuleaux place: inputs are validated before any map is read.
set(PLACE_ARGS place --robot ${CLI_TEST_DATA}/planar_2r.urdf --irm ${CLI_TEST_DATA}/nothing.h5)
reuleaux_cli_test(place_bad_method ARGS ${PLACE_ARGS} --tasks ${CLI_TEST_DATA}/tasks/two_tasks.yaml
                  --method best FAIL "--method 'best': expected pca, grasp-reachability")
reuleaux_cli_test(place_nan_task ARGS ${PLACE_ARGS} --tasks ${CLI_TEST_DATA}/tasks/nan.yaml
                  FAIL "nan.yaml: line 3: task 0 \\('p'\\): position has a non-finite value")
reuleaux_cli_test(place_unknown_frame ARGS ${PLACE_ARGS} --tasks ${CLI_TEST_DATA}/tasks/unknown_frame.csv
                  FAIL "unknown_frame.csv: line 2: task 0 \\('a'\\): unknown frame 'table' \\(known: base_link")
reuleaux_cli_test(place_not_unit ARGS ${PLACE_ARGS} --tasks ${CLI_TEST_DATA}/tasks/not_unit.json
                  FAIL "not_unit.json: line 1: task 0 \\('q'\\): orientation quaternion")
reuleaux_cli_test(place_missing_map ARGS ${PLACE_ARGS} --tasks ${CLI_TEST_DATA}/tasks/two_tasks.yaml
                  FAIL "nothing.h5: inverse reachability map file does not exist")
reuleaux_cli_test(place_user_needs_bases ARGS ${PLACE_ARGS} --tasks ${CLI_TEST_DATA}/tasks/two_tasks.yaml
                  --method user FAIL "--method user needs --bases FILE")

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
reuleaux_cli_test(collision_analyse_srdf ARGS collision analyse ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf
                  --samples 200 -o ${CMAKE_CURRENT_BINARY_DIR}/ur5_like_analysed.srdf
                  PASS "pairs disabled .*written: .*ur5_like_analysed.srdf")
reuleaux_cli_test(collision_analyse_bad_format ARGS collision analyse ${CLI_TEST_DATA}/planar_2r.urdf
                  --format xml -o ${CMAKE_CURRENT_BINARY_DIR}/never.xml FAIL "--format: xml not in")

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
                  EXIT 2 PASS "prediction: +unreachable")
add_test(NAME cli.batch_queries
         COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:reuleaux_cli>" -DMAP=${TEST_MAP}
                 -DURDF=${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf -DTIP=tool0
                 -DDIR=${MAP_DIR}/batch -P ${CMAKE_CURRENT_SOURCE_DIR}/batch_queries.cmake)
set_tests_properties(cli.batch_queries PROPERTIES FIXTURES_REQUIRED test_map)
reuleaux_map_test(map_query_needs_a_pose ARGS map query ${TEST_MAP}
                  FAIL "needs --pose x y z qx qy qz qw or --poses FILE")
reuleaux_map_test(map_query_bad_poses ARGS map query ${TEST_MAP} --poses
                  ${CLI_TEST_DATA}/bad/task_hex.csv FAIL "column 'x': '0x1p3' is not a number")
reuleaux_map_test(map_info_junk ARGS map info ${MAP_DIR}/junk.h5 FAIL "junk.h5: not an HDF5 file")
reuleaux_map_test(map_info_missing ARGS map info ${MAP_DIR}/missing.h5
                  FAIL "missing.h5: file does not exist")
reuleaux_map_test(map_inverse_unwritable ARGS map inverse ${TEST_MAP} -o ${MAP_DIR}/no/such/dir/x.h5
                  FAIL "x.h5: cannot create the file")
reuleaux_map_test(map_export_bad_format ARGS map export ${TEST_MAP} --format xml -o ${MAP_DIR}/x
                  FAIL "format")
reuleaux_map_test(map_export_ply_binary ARGS map export ${TEST_MAP} --format ply-binary --poses
                  -o ${MAP_DIR}/poses.ply PASS "wrote .*poses.ply \\([0-9]+ poses\\)")
reuleaux_map_test(map_export_pcd ARGS map export ${TEST_MAP} --format pcd -o ${MAP_DIR}/spheres.pcd
                  PASS "wrote .*spheres.pcd \\([0-9]+ spheres\\)")
reuleaux_map_test(map_export_solutions ARGS map export ${TEST_MAP} --format csv --solutions
                  -o ${MAP_DIR}/solutions.csv PASS "wrote .*solutions.csv \\([0-9]+ joint solutions\\)")
reuleaux_map_test(map_export_solutions_as_ply ARGS map export ${TEST_MAP} --format ply --solutions
                  -o ${MAP_DIR}/solutions.ply FAIL "--solutions is written as CSV or JSON, not ply")
reuleaux_map_test(map_export_poses_and_solutions ARGS map export ${TEST_MAP} --format csv --poses
                  --solutions -o ${MAP_DIR}/both.csv FAIL "--poses and --solutions exclude each other")
reuleaux_map_test(map_export_capability_pcd ARGS map capability ${TEST_MAP} -o ${MAP_DIR}/export_cap.h5
                  PASS "wrote .*export_cap.h5")
set_tests_properties(cli.map_export_capability_pcd PROPERTIES FIXTURES_SETUP export_cap)
reuleaux_cli_test(map_export_cones ARGS map export ${MAP_DIR}/export_cap.h5 --format pcd-ascii
                  -o ${MAP_DIR}/cones.pcd PASS "wrote .*cones.pcd \\([0-9]+ capability shapes\\)")
reuleaux_cli_test(map_export_cones_have_no_poses ARGS map export ${MAP_DIR}/export_cap.h5
                  --format csv --poses -o ${MAP_DIR}/cone_poses.csv
                  FAIL "export_cap.h5 is a capability map: it has no poses or joint solutions")
set_tests_properties(cli.map_export_cones cli.map_export_cones_have_no_poses PROPERTIES
                     FIXTURES_REQUIRED export_cap)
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
reuleaux_cli_test(map_create_zero_ik_budget
                  ARGS map create ${CLI_TEST_DATA}/planar_2r.urdf --ik-budget 0 -o ${MAP_DIR}/x.h5
                  FAIL "--ik-budget: must be a whole number in \\[1, 1000000\\], got 0")

reuleaux_cli_test(map_create_ur5_like
                  ARGS map create ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf
                       --resolution 0.2 --radius 0.8 --no-collision -o ${MAP_DIR}/ur5_like.h5
                  PASS "wrote .*ur5_like.h5: [0-9]+ spheres")
add_test(NAME cli.map_interrupt_resume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_resume.sh $<TARGET_FILE:reuleaux_cli>
                 ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf ${MAP_DIR}/resume)
set_tests_properties(cli.map_interrupt_resume PROPERTIES SKIP_RETURN_CODE 77)
set(UR5_LIKE_URDF ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf)
# Before the work: its size, time and memory; the default workspace from the tool's reach.
reuleaux_cli_test(map_create_says_its_work
                  ARGS map create ${UR5_LIKE_URDF} --resolution 0.3 --no-collision --threads 2
                       -o ${MAP_DIR}/ur5_like_work.h5
                  PASS "wrote .*ur5_like_work.h5"
                  STDERR "map: [0-9]+ voxels x 50 poses \\(cube:half_width=[0-9.]+,lattice=centred: the tool's reach [0-9.]+ m with a safety margin, plus one voxel; resolution 0.3 m\\).*\nwork: ([0-9]+) voxels x 50 poses = [0-9.]+( M)? poses, about [0-9.e-]+ (s|min|h) on 2 threads, at most [0-9.]+ MiB\n")
# Progress on a pipe: plain lines, one per interval; none for a short build; the interval checked.
add_test(NAME cli.map_progress_lines
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/progress_lines.sh $<TARGET_FILE:reuleaux_cli>
                 ${UR5_LIKE_URDF} ${MAP_DIR}/progress)
set_tests_properties(cli.map_progress_lines PROPERTIES SKIP_RETURN_CODE 77)
# --evaluate: a coarse map is weak (warnings), and its evaluation is in the file for map info.
reuleaux_cli_test(map_create_evaluate
                  ARGS map create ${UR5_LIKE_URDF} --resolution 0.2 --no-collision --evaluate 300
                       -o ${MAP_DIR}/ur5_like_evaluated.h5
                  PASS "evaluation against exact IK \\(ik=ur,collision=none. Wilson 95 % intervals\\), recorded in the file:\nuniform poses .*\\(300 poses\\):\n  confusion: .*recall: .*fk poses .*recall:"
                  STDERR "evaluated in [0-9.]+ s on 300 uniform and [0-9]+ fk poses\n.*warning: map evaluation on the (uniform|fk) poses \\([0-9]+\\): [^\n]*(precision|recall) [0-9.]+ [^\n]*below 0.9")
set_tests_properties(cli.map_create_evaluate PROPERTIES FIXTURES_SETUP evaluated_map)
reuleaux_cli_test(map_info_shows_the_evaluation ARGS map info ${MAP_DIR}/ur5_like_evaluated.h5
                  PASS "evaluation \\(uniform poses, 300, seed 1, exact ik=ur,collision=none. Wilson 95 %\\):\n  accuracy +[0-9.]+ \\[.*evaluation \\(fk poses, [0-9]+, seed 1")
set_tests_properties(cli.map_info_shows_the_evaluation PROPERTIES FIXTURES_REQUIRED evaluated_map)
reuleaux_cli_test(map_create_bad_evaluate
                  ARGS map create ${UR5_LIKE_URDF} --evaluate -3 -o ${MAP_DIR}/never.h5
                  FAIL "--evaluate")
add_test(NAME cli.automatic_acm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/automatic_acm.sh $<TARGET_FILE:reuleaux_cli>
                 ${UR5_LIKE_URDF} ${MAP_DIR}/automatic_acm)
add_test(NAME cli.map_full_disk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:reuleaux_cli>
                 ${UR5_LIKE_URDF} ${MAP_DIR}/full_disk)

# --- one consistent command line ---------------------------------------------------------------
set(UR5_LIKE ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf)
set(UR5_LIKE_SRDF ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.srdf)
set(ARM7 ${PROJECT_SOURCE_DIR}/data/robots/arm7/arm7.urdf)
reuleaux_cli_test(info_robot_option ARGS info --robot ${CLI_TEST_DATA}/planar_2r.urdf
                  PASS "chain: +base_link -> tip \\(2 DOF")
# The planar 2R arm stretches to 1.5 m, its offsets' sum: the sampled bound with its margin is
# cut back to that.
reuleaux_cli_test(info_workspace_reach ARGS info ${CLI_TEST_DATA}/planar_2r.urdf
                  PASS "reach radius: 1.500 m .*\nworkspace: +1.500 m \\(the tool's sampled reach")
reuleaux_cli_test(info_workspace_reach_json ARGS info ${UR5_LIKE} --json
                  PASS "\"reach_radius_m\": 1.328[0-9]*,\n +\"workspace_reach_m\": 1.06[0-9]*,")
reuleaux_cli_test(info_json ARGS info ${CLI_TEST_DATA}/planar_2r.urdf --json
                  PASS "\"chain\": {\n +\"base_link\": \"base_link\",\n +\"tip_link\": \"tip\",\n +\"dof\": 2")
reuleaux_cli_test(info_srdf_only_group ARGS info ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF}
                  PASS "chain: +base_link -> tool0 \\(6 DOF; SRDF group 'manipulator', the SRDF's only serial group")
reuleaux_cli_test(info_unknown_group_lists ARGS info ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF} --group legs
                  FAIL "no planning group named 'legs' \\(groups: 'manipulator', 'endeffector'\\)")
reuleaux_cli_test(info_plurals ARGS info ${CLI_TEST_DATA}/package_mesh.urdf
                  --package-path ${CLI_TEST_DATA}/packages PASS "1 collision shape,")
reuleaux_cli_test(help_exit_status ARGS info --help
                  PASS "Exit status: 0 success, 1 error .*2 no answer")
reuleaux_cli_test(help_defaults ARGS place --help
                  PASS "--method TEXT=pca .*-n,--count [^\n]*=5\n")
reuleaux_cli_test(ik_solved ARGS ik ${UR5_LIKE} --tip tool0 --pose 0.4 0.2 0.3 1 0 0 0
                  PASS "status: +solved, [0-9]+ solutions")
reuleaux_cli_test(ik_unreachable ARGS ik --robot ${UR5_LIKE} --tip tool0 --pose 3 0 0 0 0 0 1
                  EXIT 2 PASS "status: +out of reach, 0 solutions")
reuleaux_cli_test(ik_json ARGS ik ${UR5_LIKE} --tip tool0 --pose 0.4 0.2 0.3 1 0 0 0 --json
                  PASS "\"solved\": true,.*\"solutions\": \\[\n +{\n +\"q\": \\[")
reuleaux_cli_test(ik_all_solutions_needs_poses ARGS ik ${UR5_LIKE} --tip tool0 --pose 0.4 0.2 0.3 1 0 0 0
                  --all-solutions FAIL "--all-solutions is for --poses")
reuleaux_cli_test(ik_shoulder ARGS ik ${ARM7} --tip arm7_link_ee --ik shoulder:16
                  --pose 0.3 0.2 0.6 1 0 0 0
                  PASS "solver: +shoulder \\(closed form over sampled free joints\\)\nstatus: +solved")
reuleaux_cli_test(ik_shoulder_bad_count ARGS ik ${ARM7} --tip arm7_link_ee --ik shoulder:many
                  --pose 0.3 0.2 0.6 1 0 0 0
                  FAIL "IK solver 'shoulder:many': the number of joint-7 values must be a whole number >= 1")
reuleaux_cli_test(ik_shoulder_refused ARGS ik ${UR5_LIKE} --tip tool0 --ik shoulder
                  --pose 0.4 0.2 0.3 1 0 0 0
                  FAIL "does not fit the shoulder solver: 6 joints")
reuleaux_cli_test(ik_json_unreachable ARGS ik ${UR5_LIKE} --tip tool0 --pose 3 0 0 0 0 0 1 --json
                  EXIT 2 PASS "\"solved\": false,.*\"solutions\": \\[\\]")
reuleaux_cli_test(collision_analyse_json ARGS collision analyse --robot ${UR5_LIKE}
                  --srdf ${UR5_LIKE_SRDF} --samples 200 --json -o ${CMAKE_CURRENT_BINARY_DIR}/ur5_like_json.acm.yaml
                  PASS "\"disabled_pairs\": [0-9]+,\n +\"from_srdf\": [0-9]+,")
reuleaux_map_test(map_info_json ARGS map info ${TEST_MAP} --json
                  PASS "\"kind\": \"reachability\",.*\"histogram\": {\n +\"red\": [0-9]+")
reuleaux_map_test(map_query_json ARGS map query ${TEST_MAP} --pose 0.45 0 0 0 0 0 1 --json
                  PASS "\"predicted_reachable\": true,.*\"exact\": null,\n +\"reachable\": true")
reuleaux_map_test(map_query_json_outside ARGS map query ${TEST_MAP} --pose 2 0 0 0 0 0 1 --json
                  EXIT 2 PASS "\"reachable\": false")
set_tests_properties(cli.map_create_ur5_like PROPERTIES FIXTURES_SETUP ur5_like_map)
reuleaux_cli_test(map_evaluate_robot_option
                  ARGS map evaluate ${MAP_DIR}/ur5_like.h5 --robot ${UR5_LIKE} --no-collision
                       --samples 300 --json
                  PASS "\"uniform\": {\n +\"poses\": 300,.*\"accuracy\": [01]\\.?[0-9]*")
reuleaux_cli_test(map_query_exact
                  ARGS map query ${MAP_DIR}/ur5_like.h5 --robot ${UR5_LIKE} --no-collision
                       --pose 0.4 0.2 0.3 1 0 0 0
                  PASS "exact \\(IK ur, collision none\\):\n +reachable, [0-9]+ valid solutions")
set_tests_properties(cli.map_evaluate_robot_option cli.map_query_exact PROPERTIES
                     FIXTURES_REQUIRED ur5_like_map)

# --- 4-D maps -----------------------------------------------------------------------------------
set(MAP4D ${MAP_DIR}/ur5_like_4d.h5)
reuleaux_cli_test(map_create_4d
                  ARGS map create ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF} --type 4d --resolution 0.1
                       --tilt-step 10 --per-cell 2 -o ${MAP4D}
                  PASS "wrote .*ur5_like_4d.h5: [0-9]+ cells, [0-9]+ reachable"
                  STDERR "edge cells split into 16 sub-cells each \\([0-9]+ sub-cell centres solved\\); [1-9][0-9]* sub-cells on the edge split finer \\([0-9]+ centres solved\\)\n")
set_tests_properties(cli.map_create_4d PROPERTIES FIXTURES_SETUP ur5_like_map4d)
reuleaux_cli_test(map_create_4d_split_once
                  ARGS map create ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF} --type 4d --resolution 0.15
                       --tilt-step 15 --per-cell 2 --split-edges once -o ${MAP_DIR}/split_once_4d.h5
                  PASS "wrote .*split_once_4d.h5"
                  STDERR "edge cells split into 16 sub-cells each \\([0-9]+ sub-cell centres solved\\)\n")
reuleaux_cli_test(map_create_4d_probe
                  ARGS map create ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF} --type 4d --resolution 0.15
                       --tilt-step 15 --per-cell 2 --split-edges probe -o ${MAP_DIR}/probe_4d.h5
                  PASS "wrote .*probe_4d.h5"
                  STDERR "sub-cells on the edge split finer \\([0-9]+ centres solved\\); [1-9][0-9]* finer sub-cells decided by probe points\n")
reuleaux_cli_test(map_create_4d_shoulder
                  ARGS map create ${ARM7} --tip arm7_link_ee --type 4d --ik shoulder:8
                       --resolution 0.2 --tilt-step 20 --roll-step 60 --per-cell 1
                       -o ${MAP_DIR}/arm7_4d.h5
                  PASS "wrote .*arm7_4d.h5"
                  STDERR "decided by IK shoulder at their centres but not split.*[1-9][0-9]* edge cells decided by IK \\([0-9]+ added, [0-9]+ removed\\)\n")
reuleaux_cli_test(map_create_4d_unsplit
                  ARGS map create ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF} --type 4d --resolution 0.15
                       --tilt-step 15 --per-cell 2 --split-edges off -o ${MAP_DIR}/unsplit_4d.h5
                  PASS "wrote .*unsplit_4d.h5"
                  STDERR "edge cells decided by IK \\([0-9]+ added, [0-9]+ removed\\)\n")
reuleaux_cli_test(map_info_4d ARGS map info ${MAP4D}
                  PASS "kind: +4-D reachability map\ncells: +[0-9]+ z x 18 tilt x .*first joint: +turns fully\ntool roll: +free.*\nsplit edge: +[1-9][0-9]* cells, 16 sub-cells each, [1-9][0-9]* of them split finer\nmetadata:\n.*,fine=[1-9][0-9]*")
reuleaux_cli_test(map_info_4d_json ARGS map info ${MAP4D} --json
                  PASS "\"kind\": \"reachability_4d\",.*\"free_roll\": true")
reuleaux_cli_test(map_query_4d ARGS map query ${MAP4D} --pose 0.4 0.2 0.3 1 0 0 0
                  --robot ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF}
                  PASS "map \\(4-D\\):\n +reachable\n +canonical: z 0.3 m, tilt 180.0 deg.*exact \\(IK ur, collision self\\):\n +reachable")
reuleaux_cli_test(map_query_4d_outside ARGS map query ${MAP4D} --pose 3 0 0 0 0 0 1 --json
                  EXIT 2 PASS "\"type\": \"4d\",.*\"cell\": null,.*\"reachable\": false")
reuleaux_cli_test(map_evaluate_4d ARGS map evaluate ${MAP4D} --robot ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF}
                  --samples 500 --json
                  PASS "\"collision\": \"self\",.*\"uniform\": {\n +\"poses\": 500,")
reuleaux_cli_test(map_create_4d_evaluate
                  ARGS map create ${UR5_LIKE} --type 4d --resolution 0.15 --tilt-step 15 --per-cell 1
                       --evaluate 300 -o ${MAP_DIR}/ur5_like_4d_evaluated.h5
                  PASS "wrote .*ur5_like_4d_evaluated.h5: .*recorded in the file:\nuniform poses .*\(300 poses\)"
                  STDERR "evaluated in [0-9.]+ s on 300 uniform and 300 fk poses")
# Paths are followed by one continuous trajectory; the report says where one breaks and why.
reuleaux_cli_test(place_paths ARGS place --robot ${UR5_LIKE} --no-collision --method user
                  --tasks ${CLI_TEST_DATA}/tasks/paths.yaml
                  --bases ${CLI_TEST_DATA}/tasks/origin_base.yaml
                  PASS "paths from base 1:\n +\\[x\\] seam: followed \\(9 samples\\)\n +\\[x\\] contour: followed \\(20 samples\\)\n +\\[ \\] outward: breaks at sample [0-9]+ of 41 \\(outward\\[[0-9]+\\]\\): elbow_joint would move")
reuleaux_cli_test(place_path_one_waypoint ARGS place --robot ${UR5_LIKE} --no-collision
                  --method user --tasks ${CLI_TEST_DATA}/tasks/one_waypoint.yaml
                  --bases ${CLI_TEST_DATA}/tasks/origin_base.yaml
                  FAIL "one_waypoint.yaml: line 4: path 0 \\('lonely'\\): 'waypoints' must be a list of at least two poses")
reuleaux_cli_test(place_path_joint_step_zero ARGS place --robot ${UR5_LIKE} --no-collision
                  --method user --tasks ${CLI_TEST_DATA}/tasks/paths.yaml
                  --bases ${CLI_TEST_DATA}/tasks/origin_base.yaml --path-joint-step 0
                  FAIL "--path-joint-step: must be a finite number in \\[1e-06, 10\\], got 0")
# Task poses from a mesh's surface, read back by place.
reuleaux_cli_test(tasks_from_mesh ARGS tasks from-mesh ${CLI_TEST_DATA}/meshes/unit_cube.stl
                  --spacing 0.3 --offset 0.01 -o ${CMAKE_CURRENT_BINARY_DIR}/cube_tasks.yaml
                  PASS "wrote .*cube_tasks.yaml: 300 task poses from 12 triangles")
set_tests_properties(cli.tasks_from_mesh PROPERTIES FIXTURES_SETUP cube_tasks)
reuleaux_cli_test(place_mesh_tasks ARGS place --robot ${UR5_LIKE} --no-collision --method user
                  --tasks ${CMAKE_CURRENT_BINARY_DIR}/cube_tasks.yaml
                  --bases ${CLI_TEST_DATA}/tasks/origin_base.yaml
                  PASS "\n +1 +0.0000 +0.0000 +0.0000 +0.0 +[0-9]+/300 ")
set_tests_properties(cli.place_mesh_tasks PROPERTIES FIXTURES_REQUIRED cube_tasks)
reuleaux_cli_test(tasks_from_cloud ARGS tasks from-cloud ${CLI_TEST_DATA}/clouds/table.ply
                  --offset 0.02 -o ${CMAKE_CURRENT_BINARY_DIR}/table_tasks.yaml
                  PASS "wrote .*table_tasks.yaml: 3 task poses")
set_tests_properties(cli.tasks_from_cloud PROPERTIES FIXTURES_SETUP table_tasks)
reuleaux_cli_test(place_cloud_tasks ARGS place --robot ${UR5_LIKE} --no-collision --method user
                  --tasks ${CMAKE_CURRENT_BINARY_DIR}/table_tasks.yaml
                  --bases ${CLI_TEST_DATA}/tasks/origin_base.yaml
                  PASS " 3/3 .*\n +\\[x\\] s0 ")
set_tests_properties(cli.place_cloud_tasks PROPERTIES FIXTURES_REQUIRED table_tasks)
reuleaux_cli_test(tasks_from_cloud_no_normals ARGS tasks from-cloud
                  ${CLI_TEST_DATA}/clouds/no_normals.ply -o ${CMAKE_CURRENT_BINARY_DIR}/x_tasks.yaml
                  FAIL "no_normals.ply: the points have no normals")
reuleaux_cli_test(tasks_from_mesh_missing ARGS tasks from-mesh ${CLI_TEST_DATA}/meshes/none.stl
                  -o ${CMAKE_CURRENT_BINARY_DIR}/none_tasks.yaml FAIL "none.stl")
# A weak map (four poses per sphere): the vertical method widens its search around the tasks.
reuleaux_cli_test(map_create_weak
                  ARGS map create ${UR5_LIKE} --no-collision --resolution 0.25 --radius 0.75
                       --samples fibonacci:4 -o ${MAP_DIR}/ur5_like_weak.h5
                  PASS "wrote .*ur5_like_weak.h5")
reuleaux_cli_test(map_inverse_weak ARGS map inverse ${MAP_DIR}/ur5_like_weak.h5
                  -o ${MAP_DIR}/ur5_like_weak_inv.h5 PASS "wrote .*ur5_like_weak_inv.h5")
reuleaux_cli_test(place_widened ARGS place --robot ${UR5_LIKE} --no-collision
                  --irm ${MAP_DIR}/ur5_like_weak_inv.h5 --place arm
                  --tasks ${CLI_TEST_DATA}/tasks/floor_tasks.yaml --method vertical -n 2
                  PASS "the search was widened to [0-9]+ upright bases sampled around the tasks.*\n +1 .* 3/3 ")
reuleaux_cli_test(place_not_widened ARGS place --robot ${UR5_LIKE} --no-collision
                  --irm ${MAP_DIR}/ur5_like_weak_inv.h5 --place arm --no-widen
                  --tasks ${CLI_TEST_DATA}/tasks/floor_tasks.yaml --method vertical -n 2 -o ${MAP_DIR}/not_widened.json
                  EXIT 2 PASS "no base found")
set_tests_properties(cli.map_create_weak PROPERTIES FIXTURES_SETUP ur5_like_weak)
set_tests_properties(cli.map_inverse_weak PROPERTIES FIXTURES_REQUIRED ur5_like_weak
                     FIXTURES_SETUP ur5_like_weak_inv)
set_tests_properties(cli.place_widened cli.place_not_widened PROPERTIES FIXTURES_REQUIRED ur5_like_weak_inv)
# A tool free to turn about an axis, or to tilt within a cone: validation, the map's lookup and
# the exact answers use every allowed orientation.
reuleaux_cli_test(place_free_axis ARGS place --robot ${UR5_LIKE} --no-collision --method user
                  --tasks ${CLI_TEST_DATA}/tasks/free_axis.yaml
                  --bases ${CLI_TEST_DATA}/tasks/origin_base.yaml
                  PASS " 2/3 .*\n +\\[ \\] as_given\n +\\[x\\] turning .*\n +\\[x\\] tilting ")
reuleaux_cli_test(map_query_free_axis ARGS map query ${MAP_DIR}/ur5_like_weak.h5
                  --poses ${CLI_TEST_DATA}/tasks/free_axis.yaml --robot ${UR5_LIKE} --no-collision
                  PASS "0,as_given,false,[^\n]*,false,0,out of reach\n1,turning,true,[^\n]*,true,[0-9]+,solved\n2,tilting,true,[^\n]*,true,[0-9]+,solved")
set_tests_properties(cli.map_query_free_axis PROPERTIES FIXTURES_REQUIRED ur5_like_weak)
reuleaux_cli_test(place_free_axis_bad ARGS place --robot ${UR5_LIKE} --no-collision --method user
                  --tasks ${CLI_TEST_DATA}/tasks/free_axis_bad.yaml
                  --bases ${CLI_TEST_DATA}/tasks/origin_base.yaml
                  FAIL "free_axis_bad.yaml: line 4: task 0 \\('t'\\): free_axis must be x, y or z, got 'w'")
reuleaux_cli_test(place_map4d ARGS place --robot ${UR5_LIKE} --srdf ${UR5_LIKE_SRDF} --map4d ${MAP4D}
                  --tasks ${CLI_TEST_DATA}/tasks/floor_tasks.yaml --method vertical -n 2
                  PASS "method vertical: 2 base\\(s\\).*\n +1 .* 3/3 ")
reuleaux_cli_test(place_map4d_not_vertical ARGS place --robot ${UR5_LIKE} --map4d ${MAP4D}
                  --tasks ${CLI_TEST_DATA}/tasks/floor_tasks.yaml --method pca
                  FAIL "--map4d serves --method vertical")
reuleaux_cli_test(place_map4d_and_irm ARGS place --robot ${UR5_LIKE} --map4d ${MAP4D} --irm ${MAP4D}
                  --tasks ${CLI_TEST_DATA}/tasks/floor_tasks.yaml --method vertical
                  FAIL "--map4d and --irm exclude each other")
set_tests_properties(cli.map_info_4d cli.map_info_4d_json cli.map_query_4d cli.map_query_4d_outside
                     cli.map_evaluate_4d cli.place_map4d PROPERTIES FIXTURES_REQUIRED ur5_like_map4d)
reuleaux_cli_test(map_create_4d_refused
                  ARGS map create ${UR5_LIKE} --base shoulder_link --tip tool0 --type 4d
                       -o ${MAP_DIR}/refused_4d.h5
                  FAIL "the chain shoulder_link -> tool0 of .*ur5_like.urdf has none: its first joint, shoulder_lift_joint, turns about \\(0, 1, 0\\)")
reuleaux_cli_test(map_create_4d_option_of_6d
                  ARGS map create ${UR5_LIKE} --type 4d --samples reuleaux50 -o ${MAP_DIR}/x4d.h5
                  FAIL "--samples: does not apply to --type 4d")
reuleaux_cli_test(map_create_6d_option_of_4d
                  ARGS map create ${UR5_LIKE} --tilt-step 5 -o ${MAP_DIR}/x6d.h5
                  FAIL "--tilt-step: does not apply to --type 6d")
reuleaux_cli_test(map_inverse_of_4d ARGS map inverse ${MAP4D} -o ${MAP_DIR}/inv4d.h5
                  FAIL "is a 4-D map \\(map create --type 4d\\), which this command does not read")
set_tests_properties(cli.map_inverse_of_4d PROPERTIES FIXTURES_REQUIRED ur5_like_map4d)

# Unit tests of the command line's own helpers (number formatting).
find_package(GTest REQUIRED)
add_executable(reuleaux_cli_tests test_format.cpp)
target_include_directories(reuleaux_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(reuleaux_cli_tests PRIVATE reuleaux_cli_lib GTest::gtest GTest::gtest_main)
reuleaux_target_warnings(reuleaux_cli_tests)
reuleaux_target_sanitizers(reuleaux_cli_tests)
gtest_discover_tests(reuleaux_cli_tests DISCOVERY_TIMEOUT 60)
reuleaux_map_test(map_inverse_over_input ARGS map inverse ${TEST_MAP} -o ${TEST_MAP}
                  FAIL "the output would replace the input file")
reuleaux_cli_test(place_output_over_tasks ARGS ${PLACE_ARGS} --tasks ${CLI_TEST_DATA}/tasks/two_tasks.yaml
                  -o ${CLI_TEST_DATA}/tasks/two_tasks.yaml FAIL "the output would replace the input file")

# `reuleaux info` with no chain options on every robot in ../shared/robots.
add_test(NAME cli.info_every_shared_robot
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/info_every_robot.sh $<TARGET_FILE:reuleaux_cli>
                 ${REULEAUX_SHARED_DIR})
set_tests_properties(cli.info_every_shared_robot PROPERTIES SKIP_RETURN_CODE 77)
reuleaux_tests_use_build_cache()

# The exports other tools read (PLY, PCD, capability cones, joint solutions, SRDF), read back
# by readers of the test's own (tests/cli/exports.py).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME cli.exports_read_back
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/exports.py
                   $<TARGET_FILE:reuleaux_cli> ${TEST_MAP} ${UR5_LIKE_URDF}
                   ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.srdf ${MAP_DIR}/exports)
  set_tests_properties(cli.exports_read_back PROPERTIES FIXTURES_REQUIRED test_map
                       ENVIRONMENT "REULEAUX_CACHE_DIR=${REULEAUX_TEST_CACHE_DIR}")
endif()
