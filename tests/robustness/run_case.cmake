# Runs one robustness case: -DPROGRAM=... -DCASE=... -DEXPECT_EXIT=N -DSTDERR_REGEX=... [-DSTDERR_LINES=N]
# The exit status must be EXPECT_EXIT (a crash is a signal, never a number), stdout must end the
# case with "ok", and stderr must match STDERR_REGEX (the "no current context" message) and, with
# STDERR_LINES, have exactly that many lines (one clear line, not one per call).
execute_process(COMMAND ${PROGRAM} ${CASE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit: ${rc}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "${CASE}: exit status '${rc}', expected ${EXPECT_EXIT}")
endif()
if(out MATCHES "FAILED" OR NOT out MATCHES "ok ")
  message(FATAL_ERROR "${CASE}: the program's own checks failed")
endif()
if(DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  message(FATAL_ERROR "${CASE}: stderr does not match '${STDERR_REGEX}'")
endif()
if(DEFINED STDERR_LINES)
  string(REGEX MATCHALL "\n" nl "${err}")
  list(LENGTH nl n)
  if(NOT n EQUAL STDERR_LINES)
    message(FATAL_ERROR "${CASE}: ${n} lines on stderr, expected ${STDERR_LINES}")
  endif()
endif()
