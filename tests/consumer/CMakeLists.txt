# SPDX-License-Identifier: BSD-3-Clause
# A project using an installed Reuleaux through find_package, as users do. Built by CI against the
# install prefix.
cmake_minimum_required(VERSION 3.20)
project(reuleaux_consumer LANGUAGES CXX)
find_package(reuleaux 0.1 REQUIRED)
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/solve_pose.cpp)
target_link_libraries(consumer PRIVATE reuleaux::reuleaux)
