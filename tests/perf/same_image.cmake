# Renders example5 and a generated scene twice, with the fast path and with
# --brute-force, and requires byte-identical PNG files.
foreach(scene example5 random)
  foreach(mode fast brute)
    set(extra "")
    if(mode STREQUAL "brute")
      set(extra --brute-force)
    endif()
    execute_process(COMMAND ${PROGRAM} ${scene} --width 160 --count 500 ${extra} -o same-${scene}-${mode}.png
                    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
    if(NOT code STREQUAL "0")
      message(FATAL_ERROR "${scene} ${mode}: exit ${code}\n${out}${err}")
    endif()
  endforeach()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files same-${scene}-fast.png same-${scene}-brute.png
                  RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "${scene}: the brute-force image differs from the fast one")
  endif()
endforeach()
message(STATUS "ok: the same images")
