# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks (Google Benchmark), one executable per bench_<topic>.cpp.
find_package(benchmark REQUIRED)

file(GLOB REULEAUX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${REULEAUX_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE reuleaux::reuleaux benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}")
  reuleaux_target_warnings(${name})
endforeach()
