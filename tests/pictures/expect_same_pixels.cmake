# rt-same-pixels: the same picture is the same (0), two different pictures are
# not (1), a file that is no PNG is an error (2): a comparison that could not
# fail would make the pictures' test worthless.
#   SAME REPO
cmake_minimum_required(VERSION 3.25)
set(a ${REPO}/exercises/pictures/example1.png)
set(b ${REPO}/exercises/pictures/example2.png)
foreach(case "${a};${a};0" "${a};${b};1" "${a};${REPO}/README.md;2")
  list(GET case 0 first)
  list(GET case 1 second)
  list(GET case 2 expected)
  execute_process(COMMAND ${SAME} ${first} ${second} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL expected)
    message(FATAL_ERROR "rt-same-pixels ${first} ${second}: exit ${code}, expected ${expected}\n${out}${err}")
  endif()
endforeach()
message(STATUS "ok")
