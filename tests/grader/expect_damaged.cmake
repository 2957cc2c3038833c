# Damages a copy of the reference images (DAMAGE tool, MODE), runs the
# grader on it and checks exit code and message; results.json must be
# written in every case.
#   DAMAGE SOURCE TARGET MODE PROGRAM ARGS EXIT_CODE REGEX
cmake_minimum_required(VERSION 3.25)  # string(JSON), IN_LIST
include(${CMAKE_CURRENT_LIST_DIR}/../run_and_expect.cmake)
execute_process(COMMAND ${DAMAGE} ${SOURCE} ${TARGET} ${MODE} RESULT_VARIABLE damaged)
if(NOT damaged EQUAL 0)
  message(FATAL_ERROR "could not prepare the damaged references (${damaged})")
endif()
file(REMOVE results.json)
string(REPLACE "|" ";" ARGS "${ARGS}")
rt_run_and_expect(60 ${ARGS} --references ${TARGET} --json results.json)
if(NOT EXISTS results.json)
  message(FATAL_ERROR "results.json was not written")
endif()
file(READ results.json json)
string(JSON score GET "${json}" score)
message(STATUS "ok: exit ${code}, score ${score}")
