# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks (google-benchmark): one executable per bench_<topic>.cpp.
find_package(benchmark REQUIRED)

function(reuleaux_add_benchmark name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE reuleaux::reuleaux benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}")
  reuleaux_target_warnings(${name})
  reuleaux_target_sanitizers(${name})
endfunction()

# Numeric IK, with Orocos KDL's solvers as a baseline (KDL is used here only).
find_package(orocos_kdl REQUIRED)
reuleaux_add_benchmark(bench_ik_numeric)
target_include_directories(bench_ik_numeric SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(bench_ik_numeric PRIVATE ${orocos_kdl_LIBRARIES})
