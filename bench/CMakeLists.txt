# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks (Google Benchmark): one executable per bench_<topic>.cpp, target bench_<topic>.
find_package(benchmark REQUIRED)

file(GLOB REULEAUX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${REULEAUX_BENCH_SOURCES})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE reuleaux::reuleaux benchmark::benchmark)
  target_compile_definitions(${target} PRIVATE REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}")
  reuleaux_target_warnings(${target})
endforeach()
