# Refuses a student file that reaches beyond the exercise contract: it may
# include the course's headers (core/*.h, from the build's contract folder)
# and the standard library, nothing else, and embed no files with assembly.
# The compiler's own preprocessor lists what the file includes, so no
# spelling of an #include (a macro, a path with .., an absolute path) gets by.
#
#   cmake -DCOMPILER=c++ -DSOURCE=student/sphere.cpp -DCONTRACT=build/contract
#         -DSYSTEM="dir;dir;..." -DSTAMP=... -P check_student_includes.cmake
# SYSTEM: the compiler's own include folders (CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES),
# separated by ";" or ",".
cmake_minimum_required(VERSION 3.25)
string(REPLACE "," ";" SYSTEM "${SYSTEM}")
get_filename_component(source_name ${SOURCE} NAME)
file(READ ${SOURCE} text)
if(text MATCHES "incbin")
  message(FATAL_ERROR "${SOURCE}: a student file must not embed other files (.incbin).")
endif()
execute_process(COMMAND ${COMPILER} -std=c++20 -I${CONTRACT} -M ${SOURCE}
  RESULT_VARIABLE status OUTPUT_VARIABLE dependencies ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  # A file that does not compile: the compiler says why when it builds it.
  file(TOUCH ${STAMP})
  return()
endif()
string(REPLACE "\\\n" " " dependencies "${dependencies}")
string(REGEX REPLACE "^[^:]*:" "" dependencies "${dependencies}")
string(REGEX REPLACE "[ \t\r\n]+" ";" dependencies "${dependencies}")
cmake_path(CONVERT "${CONTRACT}" TO_CMAKE_PATH_LIST contract NORMALIZE)
cmake_path(ABSOLUTE_PATH SOURCE NORMALIZE OUTPUT_VARIABLE self)
foreach(file IN LISTS dependencies)
  if(file STREQUAL "")
    continue()
  endif()
  cmake_path(ABSOLUTE_PATH file NORMALIZE OUTPUT_VARIABLE path)
  set(allowed OFF)
  foreach(folder IN ITEMS "${contract}" ${SYSTEM})
    cmake_path(NORMAL_PATH folder)
    cmake_path(IS_PREFIX folder "${path}" NORMALIZE inside)
    if(inside)
      set(allowed ON)
    endif()
  endforeach()
  if(path STREQUAL self OR allowed)
    continue()
  endif()
  message(FATAL_ERROR "${SOURCE}: it includes ${file}. A student file may include only the course's "
                      "headers (\"core/...\") and the standard library (<cmath>, <algorithm>, ...).")
endforeach()
file(TOUCH ${STAMP})
