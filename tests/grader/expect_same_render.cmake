# Renders a scene with a render program twice, as `render` does and with
# --brute-force (one thread, every object asked for every ray), and checks
# that both pictures are the same file: `render` shows the student's
# functions as they are, also where they break the contract.
#   PROGRAM SCENE
cmake_minimum_required(VERSION 3.25)
foreach(mode fast brute)
  set(args ${SCENE} --width 320 --height 240 -o ${mode}.png)
  if(mode STREQUAL "brute")
    list(APPEND args --brute-force)
  endif()
  execute_process(COMMAND ${PROGRAM} ${args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "render ${args} failed (${code}):\n${out}${err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files fast.png brute.png RESULT_VARIABLE differs)
if(differs)
  message(FATAL_ERROR "render and render --brute-force give different pictures of ${SCENE}")
endif()
message(STATUS "ok: the same picture")
