# Damages a copy of the reference images (DAMAGE tool, MODE), runs the
# grader on it and checks exit code and message; results.json must be
# written in every case.
#   DAMAGE SOURCE TARGET MODE PROGRAM ARGS EXIT_CODE REGEX
cmake_minimum_required(VERSION 3.25)  # string(JSON), IN_LIST
execute_process(COMMAND ${DAMAGE} ${SOURCE} ${TARGET} ${MODE} RESULT_VARIABLE damaged)
if(NOT damaged EQUAL 0)
  message(FATAL_ERROR "could not prepare the damaged references (${damaged})")
endif()
file(REMOVE results.json)
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${ARGS} --references ${TARGET} --json results.json
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
set(all "${out}${err}")
if(NOT "${code}" STREQUAL "${EXIT_CODE}")
  message(FATAL_ERROR "expected exit code ${EXIT_CODE}, got '${code}'. Output:\n${all}")
endif()
if(NOT all MATCHES "${REGEX}")
  message(FATAL_ERROR "output does not match '${REGEX}':\n${all}")
endif()
if(NOT EXISTS results.json)
  message(FATAL_ERROR "results.json was not written")
endif()
file(READ results.json json)
string(JSON score GET "${json}" score)
message(STATUS "ok: exit ${code}, score ${score}")
