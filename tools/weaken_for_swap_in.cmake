# Makes the objects of a swap-in worker (grader/CMakeLists.txt, Linux only):
# the worker that judges exercise N with the teacher's code for everything
# else. Of the student's objects every global symbol but N's function is
# made weak; of the teacher's objects only N's function. Linked together,
# each function is then the teacher's except N, which is the student's, and
# every call (also inside a file, also from the teacher's code) reaches that
# one definition. The objects are compiled without optimisation, so that no
# call was inlined where it stands.
#
#   cmake -DOBJCOPY=objcopy -DNM=nm -DKEEP="N=<N's mangled name>|M=<...>|..."
#         -DSTUDENT="a.o|b.o|..." -DTEACHER="c.o|..." -DOUT=<folder> -P weaken_for_swap_in.cmake
# Writes, for every exercise N, OUT/N/student-K.o and OUT/N/teacher-K.o,
# K = 0, 1, ... in list order.
cmake_minimum_required(VERSION 3.25)
file(MAKE_DIRECTORY ${OUT})
string(REPLACE "|" ";" STUDENT "${STUDENT}")  # "|"-separated: a ";" would split the command line
string(REPLACE "|" ";" TEACHER "${TEACHER}")
# Only the exercise files' objects (not a precompiled header's).
list(FILTER STUDENT INCLUDE REGEX "\\.cpp\\.o(bj)?$")
list(FILTER TEACHER INCLUDE REGEX "\\.cpp\\.o(bj)?$")

function(weaken input output symbols)
  set(arguments "")
  foreach(symbol IN LISTS symbols)
    list(APPEND arguments "--weaken-symbol=${symbol}")
  endforeach()
  execute_process(COMMAND ${OBJCOPY} ${arguments} ${input} ${output} RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "objcopy failed on ${input}: ${errors}")
  endif()
endfunction()

string(REPLACE "|" ";" KEEP "${KEEP}")

# The global symbols each student object defines (nm once per object).
set(index 0)
foreach(object IN LISTS STUDENT)
  execute_process(COMMAND ${NM} --defined-only -g ${object} OUTPUT_VARIABLE listing RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "nm failed on ${object}")
  endif()
  string(REGEX MATCHALL "[^\n]+" lines "${listing}")
  set(defined_${index} "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[0-9a-fA-F]* *[A-Z] (.+)$")
      list(APPEND defined_${index} ${CMAKE_MATCH_1})
    endif()
  endforeach()
  math(EXPR index "${index} + 1")
endforeach()

foreach(pair IN LISTS KEEP)
  string(REGEX MATCH "^([0-9]+)=(.+)$" found "${pair}")
  set(number ${CMAKE_MATCH_1})
  set(keep ${CMAKE_MATCH_2})
  file(MAKE_DIRECTORY ${OUT}/${number})
  set(index 0)
  foreach(object IN LISTS STUDENT)
    set(symbols ${defined_${index}})
    list(REMOVE_ITEM symbols ${keep})
    weaken(${object} ${OUT}/${number}/student-${index}.o "${symbols}")
    math(EXPR index "${index} + 1")
  endforeach()
  set(index 0)
  foreach(object IN LISTS TEACHER)
    weaken(${object} ${OUT}/${number}/teacher-${index}.o "${keep}")
    math(EXPR index "${index} + 1")
  endforeach()
endforeach()
