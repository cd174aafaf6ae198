# SPDX-License-Identifier: BSD-3-Clause
# Runs EXE with ARGS; passes when it exits with EXIT and the output matches: OUT (a regular
# expression) on standard output, ERR on standard error. ENV: NAME=VALUE pairs set for the run.
foreach(pair ${ENV})
  string(REGEX MATCH "^([^=]+)=(.*)$" _ "${pair}")
  set(ENV{${CMAKE_MATCH_1}} "${CMAKE_MATCH_2}")
endforeach()
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "expected exit ${EXIT}, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED OUT AND NOT out MATCHES "${OUT}")
  message(FATAL_ERROR "stdout does not match '${OUT}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(DEFINED ERR AND NOT err MATCHES "${ERR}")
  message(FATAL_ERROR "stderr does not match '${ERR}'\nstdout: ${out}\nstderr: ${err}")
endif()
message(STATUS "exit ${rc} as expected")
