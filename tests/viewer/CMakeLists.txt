# SPDX-License-Identifier: BSD-3-Clause
# Tests of the web viewer: unit tests of the server side, HTTP tests of `reuleaux view`, and the
# page in headless Chromium (served, and exported to a file).
if(NOT REULEAUX_VIEWER_ENABLED)
  message(STATUS "Viewer tests: skipped (the viewer is not built)")
  return()
endif()

add_executable(reuleaux_viewer_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_viewer.cpp
                                     ${CMAKE_CURRENT_SOURCE_DIR}/test_live.cpp)
target_link_libraries(reuleaux_viewer_tests PRIVATE reuleaux_viewer nlohmann_json::nlohmann_json
                      tinyxml2::tinyxml2 GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(reuleaux_viewer_tests PRIVATE
  REULEAUX_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  REULEAUX_VIEWER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  REULEAUX_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
reuleaux_target_warnings(reuleaux_viewer_tests)
reuleaux_target_sanitizers(reuleaux_viewer_tests)
gtest_discover_tests(reuleaux_viewer_tests DISCOVERY_TIMEOUT 60)

# End-to-end: the UR5 map, its inverse and a placement result, built once for the tests below.
set(viewer_data ${CMAKE_CURRENT_BINARY_DIR}/data)
add_test(NAME viewer.fixtures
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_fixtures.sh $<TARGET_FILE:reuleaux_cli>
                 ${REULEAUX_SHARED_DIR} ${PROJECT_SOURCE_DIR} ${viewer_data})
set_tests_properties(viewer.fixtures PROPERTIES FIXTURES_SETUP viewer_data TIMEOUT 300)

add_test(NAME viewer.http
         COMMAND ${REULEAUX_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/http_test.mjs
                 $<TARGET_FILE:reuleaux_cli> ${viewer_data})
set_tests_properties(viewer.http PROPERTIES FIXTURES_REQUIRED viewer_data TIMEOUT 120)

find_program(REULEAUX_CHROMIUM NAMES chromium chromium-browser)
set(puppeteer ${PROJECT_SOURCE_DIR}/viewer/node_modules/puppeteer-core/package.json)
# A test of the page in headless Chromium (a skipped test when Chromium or puppeteer is missing).
function(viewer_browser_test name script)
  if(REULEAUX_CHROMIUM AND EXISTS ${puppeteer})
    add_test(NAME viewer.${name}
             COMMAND ${REULEAUX_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                     $<TARGET_FILE:reuleaux_cli> ${viewer_data} ${REULEAUX_CHROMIUM}
                     ${PROJECT_SOURCE_DIR}/viewer)
    set_tests_properties(viewer.${name} PROPERTIES FIXTURES_REQUIRED viewer_data TIMEOUT 300
                         RUN_SERIAL ON)
  else()
    # Reported as skipped by ctest, with the reason in its output.
    add_test(NAME viewer.${name}
             COMMAND ${CMAKE_COMMAND} -E echo
                     "viewer.${name} skipped: needs chromium and viewer/node_modules/puppeteer-core")
    set_tests_properties(viewer.${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endif()
endfunction()
viewer_browser_test(browser browser_test.mjs)
# Interactive placement: base and task drags, save, and a flood of requests.
viewer_browser_test(live live_test.mjs)

# Bad input: a clear message naming the file or option, and a non-zero exit.
function(viewer_failure name expect)
  add_test(NAME viewer.fails_${name}
           COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:reuleaux_cli>" "-DARGS=${ARGN}"
                   -DEXIT=1 "-DERR=${expect}" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
endfunction()
viewer_failure(missing_map "nothing_here\\.h5" view --export ${CMAKE_CURRENT_BINARY_DIR}/x.html
               ${CMAKE_CURRENT_BINARY_DIR}/nothing_here.h5)
viewer_failure(bad_placement "ur5_tasks\\.yaml: not valid JSON" view --export
               ${CMAKE_CURRENT_BINARY_DIR}/x.html --placement
               ${CMAKE_CURRENT_SOURCE_DIR}/data/ur5_tasks.yaml)
viewer_failure(bad_place "--place: expected one of arm, root, got 'floor'" view --export
               ${CMAKE_CURRENT_BINARY_DIR}/x.html --place floor)
viewer_failure(bad_port "port" view --port 70000)
viewer_failure(bad_host "cannot listen on 203\\.0\\.113\\.7" view --host 203.0.113.7)
reuleaux_tests_use_build_cache()
