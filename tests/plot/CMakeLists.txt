# SPDX-License-Identifier: BSD-3-Clause
# Tests of the pictures: the library's pictures decoded again (unit tests), and the reuleaux
# command's `map plot` and `place --plot` end to end.
find_package(tinyxml2 REQUIRED)

add_library(reuleaux_plot_decode STATIC ${CMAKE_CURRENT_SOURCE_DIR}/decode.cpp)
target_link_libraries(reuleaux_plot_decode PUBLIC reuleaux::plot PRIVATE PkgConfig::CAIRO
                      tinyxml2::tinyxml2)
reuleaux_target_warnings(reuleaux_plot_decode)
reuleaux_target_sanitizers(reuleaux_plot_decode)

add_executable(reuleaux_plot_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_map_plot.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/test_placement_plot.cpp)
target_link_libraries(reuleaux_plot_tests PRIVATE reuleaux_plot_decode GTest::gtest GTest::gmock
                      GTest::gtest_main)
reuleaux_target_warnings(reuleaux_plot_tests)
reuleaux_target_sanitizers(reuleaux_plot_tests)
gtest_discover_tests(reuleaux_plot_tests DISCOVERY_TIMEOUT 60)

add_executable(reuleaux_check_picture ${CMAKE_CURRENT_SOURCE_DIR}/check_picture.cpp)
target_link_libraries(reuleaux_check_picture PRIVATE reuleaux_plot_decode)
reuleaux_target_warnings(reuleaux_check_picture)
reuleaux_target_sanitizers(reuleaux_check_picture)

# End to end on the bundled UR5-like arm: a coarse map, its inverse, pictures of both.
set(PLOT_DIR ${CMAKE_CURRENT_BINARY_DIR}/plot_cli)
set(UR5 ${PROJECT_SOURCE_DIR}/data/robots/ur5_like/ur5_like.urdf)
set(EXE $<TARGET_FILE:reuleaux_cli>)
set(CHECK $<TARGET_FILE:reuleaux_check_picture>)
add_test(NAME plot.cli.setup
         COMMAND ${CMAKE_COMMAND} -E make_directory ${PLOT_DIR})
add_test(NAME plot.cli.map_create
         COMMAND ${EXE} map create ${UR5} --resolution 0.2 --threads 2 -o ${PLOT_DIR}/ur5.h5)
add_test(NAME plot.cli.map_inverse
         COMMAND ${EXE} map inverse ${PLOT_DIR}/ur5.h5 -o ${PLOT_DIR}/ur5_inverse.h5)
set_tests_properties(plot.cli.setup PROPERTIES FIXTURES_SETUP plot_dir)
set_tests_properties(plot.cli.map_create PROPERTIES FIXTURES_SETUP plot_map
                     FIXTURES_REQUIRED plot_dir)
set_tests_properties(plot.cli.map_inverse PROPERTIES FIXTURES_SETUP plot_irm
                     FIXTURES_REQUIRED plot_map)

# Runs the command, requires exit code 0, then checks the picture.
function(reuleaux_plot_test name picture width height kind min)
  cmake_parse_arguments(T "" "FIXTURE" "ARGS" ${ARGN})
  add_test(NAME plot.cli.${name} COMMAND ${EXE} ${T_ARGS})
  set_tests_properties(plot.cli.${name} PROPERTIES FIXTURES_REQUIRED ${T_FIXTURE}
                       FIXTURES_SETUP plot_${name})
  add_test(NAME plot.cli.${name}.picture
           COMMAND ${CHECK} ${picture} ${width} ${height} ${kind} ${min})
  set_tests_properties(plot.cli.${name}.picture PROPERTIES FIXTURES_REQUIRED plot_${name})
endfunction()

reuleaux_plot_test(slice_png ${PLOT_DIR}/slice.png 900 700 classes 3 FIXTURE plot_map
                   ARGS map plot ${PLOT_DIR}/ur5.h5 -o ${PLOT_DIR}/slice.png)
reuleaux_plot_test(slice_y_svg ${PLOT_DIR}/slice_y.svg 640 480 classes 3 FIXTURE plot_map
                   ARGS map plot ${PLOT_DIR}/ur5.h5 --slice y=0 --size 640x480
                        -o ${PLOT_DIR}/slice_y.svg)
reuleaux_plot_test(histogram ${PLOT_DIR}/histogram.png 700 500 classes 5 FIXTURE plot_map
                   ARGS map plot ${PLOT_DIR}/ur5.h5 --histogram --size 700x500
                        -o ${PLOT_DIR}/histogram.png)
reuleaux_plot_test(inverse_slice ${PLOT_DIR}/inverse.png 900 700 classes 2 FIXTURE plot_irm
                   ARGS map plot ${PLOT_DIR}/ur5_inverse.h5 --slice z=0 --colors continuous
                        -o ${PLOT_DIR}/inverse.png)
reuleaux_plot_test(place ${PLOT_DIR}/place.png 900 700 placement 3 FIXTURE plot_irm
                   ARGS place --robot ${UR5} --irm ${PLOT_DIR}/ur5_inverse.h5
                        --tasks ${CMAKE_CURRENT_SOURCE_DIR}/data/ur5_tasks.yaml -n 3 -m 20
                        --scene ${CMAKE_CURRENT_SOURCE_DIR}/data/ur5_scene.yaml
                        --plot ${PLOT_DIR}/place.png)

# Bad input: non-zero exit and a message naming the file and the value.
function(reuleaux_plot_failure name expect)
  cmake_parse_arguments(T "" "FIXTURE" "ARGS" ${ARGN})
  add_test(NAME plot.cli.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=${EXE} "-DARGS=${T_ARGS}" -DEXIT=1 "-DERR=${expect}"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
  if(T_FIXTURE)
    set_tests_properties(plot.cli.${name} PROPERTIES FIXTURES_REQUIRED ${T_FIXTURE})
  endif()
endfunction()

reuleaux_plot_failure(bad_extension "out.jpg: unknown picture format '.jpg'"
                      ARGS map plot ${PLOT_DIR}/ur5.h5 -o out.jpg)
reuleaux_plot_failure(slice_outside "ur5.h5: slice z=9.000 lies outside the map" FIXTURE plot_map
                      ARGS map plot ${PLOT_DIR}/ur5.h5 --slice z=9 -o ${PLOT_DIR}/bad.png)
reuleaux_plot_failure(bad_slice "--slice 'q=1': unknown axis 'q'"
                      ARGS map plot ${PLOT_DIR}/ur5.h5 --slice q=1 -o ${PLOT_DIR}/bad.png)
reuleaux_plot_failure(bad_size "picture size '10x10': 10 px is outside"
                      ARGS map plot ${PLOT_DIR}/ur5.h5 --size 10x10 -o ${PLOT_DIR}/bad.png)
reuleaux_plot_failure(missing_map "nothing.h5"
                      ARGS map plot ${PLOT_DIR}/nothing.h5 -o ${PLOT_DIR}/bad.png)
reuleaux_plot_failure(place_bad_extension "top.bmp: unknown picture format '.bmp'"
                      ARGS place --robot ${UR5} --irm ${PLOT_DIR}/nothing.h5
                           --tasks ${CMAKE_CURRENT_SOURCE_DIR}/data/ur5_tasks.yaml --plot top.bmp)
reuleaux_tests_use_build_cache()
