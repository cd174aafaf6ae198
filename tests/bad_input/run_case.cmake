# SPDX-License-Identifier: BSD-3-Clause
# One row of the bad-input catalogue: runs EXE with ARGS (a ;-list) and checks that it exits
# with EXIT (a number), neither crashing nor being stopped, that no sanitizer spoke, and that
# its output (stderr, then stdout) contains the text EXPECT literally.
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
set(shown "command: ${EXE} ${ARGS}\nexit: ${rc}\nstdout: ${out}\nstderr: ${err}")
if(NOT rc MATCHES "^[0-9]+$")
  message(FATAL_ERROR "the command did not exit normally (crash or time-out)\n${shown}")
endif()
if(NOT rc EQUAL EXIT)
  message(FATAL_ERROR "expected exit ${EXIT}\n${shown}")
endif()
foreach(report "ERROR: AddressSanitizer" "runtime error:" "ERROR: LeakSanitizer" "std::bad_alloc")
  string(FIND "${err}${out}" "${report}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the output contains '${report}'\n${shown}")
  endif()
endforeach()
string(FIND "${err}${out}" "${EXPECT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the output does not contain '${EXPECT}'\n${shown}")
endif()
