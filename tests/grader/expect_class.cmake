# Grades a small class with tools/grader-class (its own build tree, made
# once) and checks what the teacher gets: the rows of grades.csv for the
# students whose grade is known, and report.html against grades.csv, in a
# real browser (headless Chromium) too.
#   PYTHON SOURCE WORK
cmake_minimum_required(VERSION 3.25)
set(class ${WORK}/class)
set(out ${WORK}/class-out)
file(REMOVE_RECURSE ${class} ${out})
execute_process(COMMAND ${PYTHON} ${SOURCE}/tests/grader/make_class.py ${class}
  --only anna,carla,greta,tanja,vera,william,xenia,yusuf RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "make_class.py failed")
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE}/tools/grader-class ${class} --out ${out} --build ${WORK}/class-build
  RESULT_VARIABLE code OUTPUT_VARIABLE said ERROR_VARIABLE said TIMEOUT 900)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "grader-class failed (${code}):\n${said}")
endif()
message(STATUS "${said}")
file(STRINGS ${out}/grades.csv rows)
foreach(expected IN ITEMS
    "anna,10,10,10,10,10,10,10,70,graded"
    "carla,0,0,0,0,0,0,0,0,graded"
    "tanja,10,10,10,10,0,10,10,60,ex08 crashed"
    "vera,0,0,0,0,0,0,0,0,compile error"
    "william,0,0,0,0,0,0,0,0,missing box.cpp"
    "xenia,0,0,0,0,0,0,0,0,compile error"
    "yusuf,0,10,10,10,10,10,10,60,graded")
  if(NOT expected IN_LIST rows)
    message(FATAL_ERROR "grades.csv has no row '${expected}':\n${rows}")
  endif()
endforeach()
if(NOT EXISTS ${out}/vera/compiler.txt)
  message(FATAL_ERROR "the compiler's messages for vera are missing")
endif()
file(READ ${out}/vera/compiler.txt compiler)
if(NOT compiler MATCHES "sphere.cpp")
  message(FATAL_ERROR "the compiler's messages do not name the file:\n${compiler}")
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE}/tests/grader/check_class_report.py ${out} --class-dir ${class}
    --screenshot ${WORK}/class-report.png
  RESULT_VARIABLE code OUTPUT_VARIABLE said ERROR_VARIABLE said)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "report.html:\n${said}")
endif()
message(STATUS "${said}")
