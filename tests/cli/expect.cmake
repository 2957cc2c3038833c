# Runs PROGRAM with ARGS and checks what a user would see:
#   EXIT_CODE   the exit status it must end with
#   REGEX       must match stdout + stderr
#   CREATES     (optional) a file that must exist afterwards (removed first)
#   NO_FILE     (optional) a file that must NOT exist afterwards
include(${CMAKE_CURRENT_LIST_DIR}/../run_and_expect.cmake)
if(CREATES)
  file(REMOVE ${CREATES})
endif()
if(NO_FILE)
  file(REMOVE ${NO_FILE})
endif()
string(REPLACE "|" ";" ARGS "${ARGS}")
rt_run_and_expect(60 ${ARGS})
if(CREATES AND NOT EXISTS ${CREATES})
  message(FATAL_ERROR "${CREATES} was not written. Output:\n${all}")
endif()
if(NO_FILE AND EXISTS ${NO_FILE})
  message(FATAL_ERROR "${NO_FILE} must not exist after a failure")
endif()
if(NOT "${code}" STREQUAL "0" AND all MATCHES "terminate|Segmentation|Aborted|core dumped")
  message(FATAL_ERROR "the program crashed instead of reporting an error:\n${all}")
endif()
message(STATUS "ok: exit ${code}, output matches '${REGEX}'")
