# Shared by the CTest scripts that run a program and check what a user sees
# (tests/cli/expect.cmake, tests/grader/expect_*.cmake).
#
# rt_run_and_expect(TIMEOUT ARGUMENTS...) runs PROGRAM with the arguments,
# sets `code` (its exit status) and `all` (stdout and stderr together) in the
# calling script, and stops the test unless the exit status is EXIT_CODE and,
# where REGEX is given, the output matches REGEX.
macro(rt_run_and_expect timeout)
  execute_process(COMMAND ${PROGRAM} ${ARGN}
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${timeout})
  set(all "${out}${err}")
  if(NOT "${code}" STREQUAL "${EXIT_CODE}")
    message(FATAL_ERROR "expected exit code ${EXIT_CODE}, got '${code}'. Output:\n${all}")
  endif()
  if(NOT "${REGEX}" STREQUAL "" AND NOT all MATCHES "${REGEX}")
    message(FATAL_ERROR "the output does not match '${REGEX}':\n${all}")
  endif()
endmacro()
