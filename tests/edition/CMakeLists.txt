# The tests of the student edition (tools/make-student-edition), which has no
# teacher's code: the programs start and say what they are, the pristine
# stubs score 0 in results.json, and render and render --compare work. The
# full developers' suite (tests/) runs them too (label edition), so that the
# edition cannot drift. They depend on nothing a student edits.
set(edition_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${edition_work})
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)

# rt_edition_test(NAME PROGRAM EXIT_CODE REGEX [CREATES file] ARGS ...)
function(rt_edition_test name program exit_code regex)
  cmake_parse_arguments(PARSE_ARGV 4 T "" "CREATES" "ARGS")
  list(JOIN T_ARGS "|" joined)
  add_test(NAME "edition: ${name}"
    COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:${program}>" "-DARGS=${joined}" "-DEXIT_CODE=${exit_code}"
      "-DREGEX=${regex}" "-DCREATES=${T_CREATES}" -P ${expect}
    WORKING_DIRECTORY ${edition_work})
  set_tests_properties("edition: ${name}" PROPERTIES LABELS edition)
endfunction()

rt_edition_test("grader --version" grader 0 "^grader [0-9]+[.][0-9]+" ARGS --version)
rt_edition_test("grader --list" grader 0 "2  Sphere::intersect" ARGS --list)
rt_edition_test("render --version" render 0 "^render [0-9]+[.][0-9]+" ARGS --version)
rt_edition_test("render example1 with the stubs" render 0 "wrote stubs-example1.png" CREATES stubs-example1.png
  ARGS example1 -o stubs-example1.png)
rt_edition_test("render --open writes the picture, viewer or not" render 0 "wrote open-example1.png"
  CREATES open-example1.png ARGS example1 --open -o open-example1.png)
rt_edition_test("render --compare names the teacher's picture" render 0 "teacher's picture"
  CREATES compare-main.png ARGS main --compare -o compare-main.png)

# The pristine stubs (tests/grader/stubs, a copy the student never edits):
# every code exercise 0 points.
add_library(edition_pristine_stubs OBJECT
  ${PROJECT_SOURCE_DIR}/tests/grader/stubs/sphere.cpp ${PROJECT_SOURCE_DIR}/tests/grader/stubs/plane.cpp
  ${PROJECT_SOURCE_DIR}/tests/grader/stubs/box.cpp ${PROJECT_SOURCE_DIR}/tests/grader/stubs/shading.cpp
  ${PROJECT_SOURCE_DIR}/tests/grader/stubs/cylinder.cpp ${PROJECT_SOURCE_DIR}/tests/grader/stubs/cone.cpp
  ${PROJECT_SOURCE_DIR}/tests/grader/stubs/transformed.cpp ${PROJECT_SOURCE_DIR}/tests/grader/stubs/glass.cpp
  ${PROJECT_SOURCE_DIR}/tests/grader/stubs/grid.cpp)
target_link_libraries(edition_pristine_stubs PUBLIC rt_core)
target_compile_options(edition_pristine_stubs PRIVATE $<$<NOT:$<CXX_COMPILER_ID:MSVC>>:-Wno-unused-parameter>)
rt_add_worker(edition-worker-stubs edition_pristine_stubs)
file(MAKE_DIRECTORY ${edition_work}/stubs)
add_test(NAME "edition: the pristine stubs score 0"
  COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:grader>" "-DARGS=--worker|$<TARGET_FILE:edition-worker-stubs>"
    "-DEXIT_CODE=1" "-DMODE=stubs" "-DSCORE=0" -P ${PROJECT_SOURCE_DIR}/tests/grader/expect_grading.cmake
  WORKING_DIRECTORY ${edition_work}/stubs)
set_tests_properties("edition: the pristine stubs score 0" PROPERTIES LABELS edition)
