# SPDX-License-Identifier: BSD-3-Clause
add_executable(example_solve_pose solve_pose.cpp)
target_link_libraries(example_solve_pose PRIVATE reuleaux::reuleaux)
reuleaux_target_warnings(example_solve_pose)
reuleaux_target_sanitizers(example_solve_pose)
