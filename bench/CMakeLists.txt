# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks: one executable per bench_<topic>.cpp (Google Benchmark). Built with
# -DREULEAUX_BUILD_BENCHMARKS=ON; run them from the build folder, e.g. bench/bench_kinematics.
find_package(benchmark REQUIRED)

file(GLOB REULEAUX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${REULEAUX_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE reuleaux::reuleaux benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    REULEAUX_SHARED_DIR="${REULEAUX_SHARED_DIR}"
    REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  reuleaux_target_warnings(${name})
  reuleaux_target_sanitizers(${name})
endforeach()

# The numeric IK benchmark runs Orocos KDL's position solvers as a baseline (KDL is used only
# here, never by the library).
if(TARGET bench_ik_numeric)
  find_package(orocos_kdl REQUIRED)
  target_include_directories(bench_ik_numeric SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(bench_ik_numeric PRIVATE ${orocos_kdl_LIBRARIES})
endif()
