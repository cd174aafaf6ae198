# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark executables, one per topic: bench/bench_<topic>.cpp -> target bench_<topic>.
find_package(benchmark REQUIRED)

function(reuleaux_benchmark name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE reuleaux::reuleaux benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}")
  reuleaux_target_warnings(${name})
  reuleaux_target_sanitizers(${name})
endfunction()

reuleaux_benchmark(bench_collision)
