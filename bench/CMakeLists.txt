# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks: one executable per bench_<topic>.cpp, target bench_<topic>.
find_package(benchmark REQUIRED)

file(GLOB REULEAUX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${REULEAUX_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE reuleaux::reuleaux benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}"
    REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  reuleaux_target_warnings(${name})
  reuleaux_target_sanitizers(${name})
endforeach()
