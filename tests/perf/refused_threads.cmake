# Renders main with four threads asked for while every new thread is refused
# (PRELOAD: a library whose pthread_create fails), and requires the same file
# as a normal render. 1600 x 1200 pixels: the PNG data are cut into several
# pieces for zlib, whose threads are refused as well.
set(args main --width 1600 --threads 4)
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_PRELOAD=${PRELOAD} ${PROGRAM} ${args} -o refused-threads.png
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT code STREQUAL "0")
  message(FATAL_ERROR "with every new thread refused: exit ${code}\n${out}${err}")
endif()
execute_process(COMMAND ${PROGRAM} ${args} -o normal-threads.png RESULT_VARIABLE code TIMEOUT 120)
if(NOT code STREQUAL "0")
  message(FATAL_ERROR "the normal render failed: exit ${code}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files refused-threads.png normal-threads.png RESULT_VARIABLE different)
if(different)
  message(FATAL_ERROR "the image made without extra threads differs from the normal one")
endif()
message(STATUS "ok: one thread did all the work, and the image is the same")
