# Self-tests of the grader. Labels:
#   grader        all of them
#   unit          the grader's own parts (SHA-256, catalogue, manifest, ...)
#   reference     the reference code passes every exercise
#   stubs         the pristine student/ stubs fail every code exercise
#   mutants       typical wrong solutions fail at their exercise, with its hint
#   alternatives  other correct solutions pass
#   faults        crashing, looping, throwing, NaN code is reported per exercise
#   cli           the command line and the reference-image checks
#   robustness    grader --robustness: the stress cases' lesson, never a grade
#
# A fixture folder (mutants/NAME/, alternatives/NAME/, faults/NAME/) holds the
# one exercise file it changes; the worker built for it takes the other
# files from reference/ (rt_add_grader_fixture in grader/CMakeLists.txt), and
# the judge `grader --worker worker-...` grades it. A "program" below is
# grader or grader-reference, or a worker target (named worker-...), which
# stands for `grader --worker` that worker.
find_package(doctest REQUIRED)
include(doctest)

set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(references ${PROJECT_SOURCE_DIR}/grader/references)

# ---- unit tests of the grader's parts ------------------------------------------------
add_executable(grader_selftest
  unit/main.cpp unit/test_sha256.cpp unit/test_messages.cpp unit/test_protocol.cpp unit/test_exercises.cpp
  unit/test_image_compare.cpp unit/test_references.cpp unit/test_render_check.cpp unit/test_report_files.cpp)
target_link_libraries(grader_selftest PRIVATE grader_core grader_shared rt_reference rt_graded_scenes rt_cli rt_core)
target_compile_definitions(grader_selftest PRIVATE
  RT_GRADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/grader" RT_GRADER_REFERENCE_DIR="${references}")
doctest_discover_tests(grader_selftest TEST_PREFIX "grader unit: ")
# The parts of grader --robustness (label robustness too, so that
# ctest -L robustness runs everything about it).
add_executable(grader_robustness_selftest unit/main.cpp unit/test_robustness.cpp)
target_link_libraries(grader_robustness_selftest PRIVATE rt_stress_compared grader_core grader_shared rt_reference rt_graded_scenes rt_cli rt_core)
doctest_discover_tests(grader_robustness_selftest TEST_PREFIX "grader unit: ")
# Their labels are set once CTest knows the discovered tests: doctest's
# PROPERTIES would pass a list of labels on unquoted (only the first arrives).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unit_labels.cmake
  "set_tests_properties(\${grader_selftest_TESTS} PROPERTIES LABELS \"grader;unit\")\n"
  "set_tests_properties(\${grader_robustness_selftest_TESTS} PROPERTIES LABELS \"grader;unit;robustness\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/unit_labels.cmake)

# rt_judge(PROGRAM_VAR ARGS_VAR program): the judge to run and the arguments
# that go first (--worker for a worker target).
function(rt_judge program_var args_var program)
  if(program MATCHES "^worker-")
    set(${program_var} "$<TARGET_FILE:grader>" PARENT_SCOPE)
    set(${args_var} "--worker|$<TARGET_FILE:${program}>" PARENT_SCOPE)
  else()
    set(${program_var} "$<TARGET_FILE:${program}>" PARENT_SCOPE)
    set(${args_var} "" PARENT_SCOPE)
  endif()
endfunction()

# ---- whole grading runs -----------------------------------------------------------------
# grader_run(NAME LABEL PROGRAM EXIT_CODE MODE [EXERCISE n] [HINT key] [OUTCOME o] [REGEX r] [ARGS ...])
function(grader_run name label program exit_code mode)
  cmake_parse_arguments(PARSE_ARGV 5 T "" "EXERCISE;HINT;OUTCOME;REGEX;SCORE;FORBID;MARKER;REFERENCES;VALIDATE" "ARGS")
  string(MAKE_C_IDENTIFIER "${name}" folder)
  file(MAKE_DIRECTORY ${work}/${folder})
  rt_judge(judge first ${program})
  list(PREPEND T_ARGS ${first})
  # The fixtures are graded with every exercise counting (sheets 10 to 13
  # too), as a teacher who assigns them grades: then a failure sets the exit status.
  if(label MATCHES "^(mutants|alternatives|faults)$")
    list(APPEND T_ARGS --points ${PROJECT_SOURCE_DIR}/grader/points-chapter4.json)
  endif()
  list(JOIN T_ARGS "|" joined)
  add_test(NAME "grader ${label}: ${name}"
    COMMAND ${CMAKE_COMMAND} "-DPROGRAM=${judge}" "-DARGS=${joined}" "-DEXIT_CODE=${exit_code}"
      "-DMODE=${mode}" "-DEXERCISE=${T_EXERCISE}" "-DHINT=${T_HINT}" "-DOUTCOME=${T_OUTCOME}" "-DREGEX=${T_REGEX}"
      "-DSCORE=${T_SCORE}" "-DFORBID=${T_FORBID}" "-DMARKER=${T_MARKER}" "-DREFERENCES=${T_REFERENCES}"
      "-DCOMMITTED=${references}" "-DVALIDATE=${T_VALIDATE}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_grading.cmake
    WORKING_DIRECTORY ${work}/${folder})
  set_tests_properties("grader ${label}: ${name}" PROPERTIES LABELS "grader;${label}")
endfunction()

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(validate "${Python3_EXECUTABLE}|${CMAKE_CURRENT_SOURCE_DIR}/check_report_files.py")
endif()
grader_run("every exercise passes" reference grader-reference 0 all_pass SCORE 70 VALIDATE "${validate}"
  REGEX "Sphere::intersect +14/14 +1/1 +passed")
grader_run("every exercise passes, in German" reference grader-reference 0 all_pass ARGS --lang de
  REGEX "Alle hier geprüften Aufgaben sind bestanden")
# Sheets 10 to 13 count once the teacher's points file says so: 190 points.
grader_run("every exercise passes, sheets 10 to 13 counting" reference grader-reference 0 all_pass SCORE 190
  ARGS --points ${PROJECT_SOURCE_DIR}/grader/points-chapter4.json REGEX "Cylinder::intersect +14/14 +1/1 +passed")

# The pristine stubs, exactly as a student gets them: a committed copy
# (stubs/), so that the suite says the same before and after a student's
# work in student/. .ci/run checks that the copy equals student/.
add_library(grader_pristine_stubs OBJECT
  ${CMAKE_CURRENT_SOURCE_DIR}/stubs/sphere.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stubs/plane.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stubs/box.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stubs/shading.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stubs/cylinder.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stubs/cone.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stubs/transformed.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stubs/glass.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stubs/grid.cpp)
target_link_libraries(grader_pristine_stubs PUBLIC rt_core)
if(NOT MSVC)
  target_compile_options(grader_pristine_stubs PRIVATE -Wno-unused-parameter)
endif()
rt_add_worker(worker-stubs grader_pristine_stubs)
set_target_properties(worker-stubs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader-fixtures)
grader_run("every code exercise fails: not implemented yet" stubs worker-stubs 1 stubs SCORE 0 VALIDATE "${validate}"
  REGEX "2 Sphere::intersect +[0-9]+/14 +0/1 +not implemented yet")
grader_run("every code exercise fails, sheets 10 to 13 counting" stubs worker-stubs 1 stubs SCORE 0
  ARGS --points ${PROJECT_SOURCE_DIR}/grader/points-chapter4.json REGEX "18 Transformed::intersect +[0-9]+/8 +0/1 +not implemented yet")

# ---- fixtures -----------------------------------------------------------------------------
# grader_fixture(KIND NAME FILE ...): KIND mutant (fails at EXERCISE with HINT),
# alternative (passes) or fault (fails at EXERCISE with OUTCOME/HINT).
function(grader_fixture kind name file)
  cmake_parse_arguments(PARSE_ARGV 3 G "SWAP" "" "")
  set(program worker-${kind}-${name})
  if(G_SWAP)
    rt_add_grader_fixture(${program} ${CMAKE_CURRENT_SOURCE_DIR}/${kind}s/${name}/${file} SWAP)
  else()
    rt_add_grader_fixture(${program} ${CMAKE_CURRENT_SOURCE_DIR}/${kind}s/${name}/${file})
  endif()
  set(ARGN ${G_UNPARSED_ARGUMENTS})
  if(kind STREQUAL "alternative")
    grader_run(${name} alternatives ${program} 0 all_pass ${ARGN})
  else()
    grader_run(${name} ${kind}s ${program} 1 wrong ${ARGN})
  endif()
endfunction()

grader_fixture(mutant ex02_far_root sphere.cpp EXERCISE 2 HINT ex02.hint.far_root)
grader_fixture(mutant ex02_negative_t sphere.cpp EXERCISE 2 HINT ex02.hint.not_positive)
grader_fixture(mutant ex02_epsilon_no_enter_test sphere.cpp EXERCISE 2 HINT ex02.hint.inside)
grader_fixture(mutant ex02_self_hit sphere.cpp EXERCISE 2 HINT ex02.hint.self_hit)
grader_fixture(mutant ex02_forgot_a sphere.cpp EXERCISE 2 HINT ex02.hint.forgot_a)
grader_fixture(mutant ex02_discriminant_without_4 sphere.cpp EXERCISE 2 HINT ex02.hint.discriminant)
grader_fixture(mutant ex02_discriminant_flipped sphere.cpp EXERCISE 2 HINT ex02.hint.missed)
grader_fixture(mutant ex04_not_normalised sphere.cpp EXERCISE 4 HINT ex04.hint.not_normalised)
grader_fixture(mutant ex04_inward sphere.cpp EXERCISE 4 HINT ex04.hint.inward)
grader_fixture(mutant ex04_forgot_centre sphere.cpp EXERCISE 4 HINT ex04.hint.forgot_centre)
grader_fixture(mutant ex05_missing_max shading.cpp EXERCISE 5 HINT ex05.hint.missing_max)
grader_fixture(mutant ex05_absolute_value shading.cpp EXERCISE 5 HINT ex05.hint.absolute_value)
grader_fixture(mutant ex05_wrong_sign shading.cpp EXERCISE 5 HINT ex05.hint.wrong_sign)
grader_fixture(mutant ex05_min_instead_of_max shading.cpp EXERCISE 5 HINT ex05.hint.min_instead_of_max)
grader_fixture(mutant ex05_sine shading.cpp EXERCISE 5 HINT ex05.hint.sine)
grader_fixture(mutant ex05_int_abs shading.cpp EXERCISE 5 HINT common.hint.int_abs)
grader_fixture(mutant ex02_unit_w sphere.cpp EXERCISE 2 HINT ex02.hint.unit_w)
grader_fixture(mutant ex02_float sphere.cpp EXERCISE 2 HINT common.hint.float)
# These three give the same colours in the checks: the hint lists the mistakes that fit.
grader_fixture(mutant ex10_forgot_start shading.cpp EXERCISE 10 HINT ex10.hint.several)
grader_fixture(mutant ex10_sign_of_c_prime shading.cpp EXERCISE 10 HINT ex10.hint.several)
grader_fixture(mutant ex10_mirror_point shading.cpp EXERCISE 10 HINT ex10.hint.several)
grader_fixture(mutant ex07_no_side_test plane.cpp EXERCISE 7 HINT ex07.hint.wrong_side)
grader_fixture(mutant ex07_negative_s plane.cpp EXERCISE 7 HINT ex07.hint.not_positive)
grader_fixture(mutant ex07_sign_error plane.cpp EXERCISE 7 HINT ex07.hint.missed)
grader_fixture(mutant ex07_zero_for_miss plane.cpp EXERCISE 7 HINT ex07.hint.zero_for_miss)
grader_fixture(mutant ex07_normalised_n_only plane.cpp EXERCISE 7 HINT ex07.hint.normalised_n_only)
grader_fixture(mutant ex08_not_scaled box.cpp EXERCISE 8 HINT ex08.hint.not_scaled)
grader_fixture(mutant ex08_inward box.cpp EXERCISE 8 HINT ex08.hint.inward)
# With swap-in (Linux), a wrong exercise 9 leaves exercise 10 its full points,
# and a wrong box normal costs exercise 10 nothing either.
if(RT_SWAP_IN)
  grader_fixture(mutant ex09_sign shading.cpp SWAP EXERCISE 9 HINT ex09.hint.sign)
  grader_fixture(mutant ex08_exact_comparison box.cpp SWAP EXERCISE 8 HINT ex08.hint.exact_comparison)
else()
  grader_fixture(mutant ex09_sign shading.cpp EXERCISE 9 HINT ex09.hint.sign)
  grader_fixture(mutant ex08_exact_comparison box.cpp EXERCISE 8 HINT ex08.hint.exact_comparison)
endif()
grader_fixture(mutant ex09_factor_two shading.cpp EXERCISE 9 HINT ex09.hint.factor_two)
grader_fixture(mutant ex09_swapped shading.cpp EXERCISE 9 HINT ex09.hint.swapped)
grader_fixture(mutant ex10_depth_decreased shading.cpp EXERCISE 10 HINT ex10.hint.depth_decreased)
grader_fixture(mutant ex10_miss_not_black shading.cpp EXERCISE 10 HINT ex10.hint.miss_not_black)
grader_fixture(mutant ex10_traces_c shading.cpp EXERCISE 10 HINT ex10.hint.used_c)
grader_fixture(mutant ex10_depth_reset shading.cpp EXERCISE 10 HINT ex10.hint.crash OUTCOME crashed)

grader_fixture(alternative ex02_half_b sphere.cpp)
grader_fixture(alternative ex02_geometric sphere.cpp)
grader_fixture(alternative ex02_stable_quadratic sphere.cpp)
grader_fixture(alternative ex04_divide_by_r sphere.cpp)
grader_fixture(alternative ex04_inverse_length sphere.cpp)
grader_fixture(alternative ex05_ternary shading.cpp)
grader_fixture(alternative ex05_normalised_cosine shading.cpp)
grader_fixture(alternative ex07_distance_first plane.cpp)
grader_fixture(alternative ex07_unit_normal plane.cpp)
grader_fixture(alternative ex08_nearest_face box.cpp)
grader_fixture(alternative ex08_relative_epsilon box.cpp)
grader_fixture(alternative ex09_projection shading.cpp)
grader_fixture(alternative ex09_reversed_sum shading.cpp)
grader_fixture(alternative ex10_isinf_test shading.cpp)
grader_fixture(alternative ex10_inline_projection shading.cpp)

# Sheet 10: cylinders (12, 13) and cones (15, 16). Each mutant file has the
# other exercise of its file right, so that only its own exercise fails.
grader_fixture(mutant ex12_no_height_test cylinder.cpp EXERCISE 12 HINT ex12.hint.height)
grader_fixture(mutant ex12_no_lids cylinder.cpp EXERCISE 12 HINT ex12.hint.lids)
grader_fixture(mutant ex12_not_across cylinder.cpp EXERCISE 12 HINT ex12.hint.not_across)
grader_fixture(mutant ex12_no_outside_test cylinder.cpp EXERCISE 12 HINT ex12.hint.inside)
grader_fixture(mutant ex13_no_lids cylinder.cpp EXERCISE 13 HINT ex13.hint.lids)
grader_fixture(mutant ex13_not_across cylinder.cpp EXERCISE 13 HINT ex13.hint.not_across)
grader_fixture(mutant ex13_inward cylinder.cpp EXERCISE 13 HINT ex13.hint.inward)
grader_fixture(mutant ex13_not_normalised cylinder.cpp EXERCISE 13 HINT ex13.hint.not_normalised)
grader_fixture(mutant ex15_mirror_cone cone.cpp EXERCISE 15 HINT ex15.hint.mirror_cone)
grader_fixture(mutant ex15_no_base cone.cpp EXERCISE 15 HINT ex15.hint.base)
grader_fixture(mutant ex15_cos_not_squared cone.cpp EXERCISE 15 HINT ex15.hint.cos_squared)
grader_fixture(mutant ex15_no_outside_test cone.cpp EXERCISE 15 HINT ex15.hint.inside)
grader_fixture(mutant ex16_not_tilted cone.cpp EXERCISE 16 HINT ex16.hint.not_tilted)
grader_fixture(mutant ex16_no_base cone.cpp EXERCISE 16 HINT ex16.hint.base)
grader_fixture(mutant ex16_tilted_wrong_way cone.cpp EXERCISE 16 HINT ex16.hint.tilted_wrong_way)
grader_fixture(mutant ex16_inward cone.cpp EXERCISE 16 HINT ex16.hint.inward)
grader_fixture(alternative cylinder_plain cylinder.cpp)
grader_fixture(alternative ex12_slabs cylinder.cpp)
grader_fixture(alternative ex13_cross_product cylinder.cpp)
grader_fixture(alternative cone_plain cone.cpp)
grader_fixture(alternative ex15_tangent cone.cpp)
grader_fixture(alternative ex16_geometric cone.cpp)

# Sheet 11: affine maps (18, 19).
grader_fixture(mutant ex18_shifted_direction transformed.cpp EXERCISE 18 HINT ex18.hint.shifted_direction)
grader_fixture(mutant ex18_used_A transformed.cpp EXERCISE 18 HINT ex18.hint.used_A)
grader_fixture(mutant ex18_forgot_b transformed.cpp EXERCISE 18 HINT ex18.hint.forgot_b)
grader_fixture(mutant ex18_normalised_direction transformed.cpp EXERCISE 18 HINT ex18.hint.normalised_direction)
grader_fixture(mutant ex19_used_A transformed.cpp EXERCISE 19 HINT ex19.hint.used_A)
grader_fixture(mutant ex19_no_transpose transformed.cpp EXERCISE 19 HINT ex19.hint.no_transpose)
grader_fixture(mutant ex19_not_normalised transformed.cpp EXERCISE 19 HINT ex19.hint.not_normalised)
grader_fixture(mutant ex19_point_not_mapped transformed.cpp EXERCISE 19 HINT ex19.hint.point_not_mapped)
grader_fixture(alternative transformed_plain transformed.cpp)
grader_fixture(alternative ex18_inverse_each_time transformed.cpp)
grader_fixture(alternative ex19_rows transformed.cpp)

# Sheet 12: glass (22, 23, 24). Each file has the other two exercises right.
grader_fixture(mutant ex22_eta_inverted glass.cpp EXERCISE 22 HINT ex22.hint.eta_inverted)
grader_fixture(mutant ex22_no_total_reflection glass.cpp EXERCISE 22 HINT ex22.hint.no_total_reflection)
grader_fixture(mutant ex22_c_as_direction glass.cpp EXERCISE 22 HINT ex22.hint.c_as_direction)
grader_fixture(mutant ex22_cos_for_sin glass.cpp EXERCISE 22 HINT ex22.hint.cos_for_sin)
grader_fixture(mutant ex23_schlick glass.cpp EXERCISE 23 HINT ex23.hint.schlick)
grader_fixture(mutant ex23_only_s glass.cpp EXERCISE 23 HINT ex23.hint.only_s)
grader_fixture(mutant ex23_not_squared glass.cpp EXERCISE 23 HINT ex23.hint.not_squared)
grader_fixture(mutant ex23_no_total_reflection glass.cpp EXERCISE 23 HINT ex23.hint.no_total_reflection)
grader_fixture(mutant ex24_swapped glass.cpp EXERCISE 24 HINT ex24.hint.swapped)
grader_fixture(mutant ex24_eta_inside glass.cpp EXERCISE 24 HINT ex24.hint.eta_inside)
grader_fixture(mutant ex24_depth_decreased glass.cpp EXERCISE 24 HINT ex24.hint.depth_decreased)
grader_fixture(mutant ex24_reflection_shader glass.cpp EXERCISE 24 HINT ex24.hint.reflection_shader)
grader_fixture(mutant ex24_not_turned glass.cpp EXERCISE 24 HINT ex24.hint.from_inside)
grader_fixture(alternative ex22_angles glass.cpp)
grader_fixture(alternative ex22_incoming glass.cpp)
grader_fixture(alternative ex23_angles glass.cpp)
grader_fixture(alternative ex23_indices glass.cpp)
grader_fixture(alternative ex24_two_sides glass.cpp)
grader_fixture(alternative glass_plain glass.cpp)

# Sheet 13: a grid of one's own (27, 28, 29). Each file has the other two exercises right.
grader_fixture(mutant ex27_not_clamped grid.cpp EXERCISE 27 HINT ex27.hint.not_clamped)
grader_fixture(mutant ex27_rounded grid.cpp EXERCISE 27 HINT ex27.hint.rounded)
grader_fixture(mutant ex27_from_origin grid.cpp EXERCISE 27 HINT ex27.hint.from_origin)
grader_fixture(mutant ex27_clamped_to_n grid.cpp EXERCISE 27 HINT ex27.hint.clamped_to_n)
grader_fixture(mutant ex28_corners grid.cpp EXERCISE 28 HINT ex28.hint.corners)
grader_fixture(mutant ex28_exclusive_upper grid.cpp EXERCISE 28 HINT ex28.hint.exclusive_upper)
grader_fixture(mutant ex28_centre grid.cpp EXERCISE 28 HINT ex28.hint.centre)
grader_fixture(mutant ex28_planes_everywhere grid.cpp EXERCISE 28 HINT ex28.hint.plane)
grader_fixture(mutant ex29_stopped_early grid.cpp EXERCISE 29 HINT ex29.hint.stopped_early)
grader_fixture(mutant ex29_no_unbounded grid.cpp EXERCISE 29 HINT ex29.hint.unbounded)
grader_fixture(mutant ex29_tie_last grid.cpp EXERCISE 29 HINT ex29.hint.tie)
grader_fixture(mutant ex29_walks_everything grid.cpp EXERCISE 29 HINT ex29.hint.work)
grader_fixture(mutant ex29_no_tie_rule grid.cpp EXERCISE 29 HINT ex29.hint.tie)
grader_fixture(mutant ex29_stop_on_wall grid.cpp EXERCISE 29 HINT ex29.hint.tie)
grader_fixture(alternative ex27_fraction_of_box grid.cpp)
grader_fixture(alternative ex28_overlap_test grid.cpp)
grader_fixture(alternative ex29_mailbox grid.cpp)
grader_fixture(alternative grid_plain grid.cpp)

grader_fixture(fault segfault box.cpp EXERCISE 8 OUTCOME crashed
  REGEX "Box::get_normal .*CRASHED.*SIGSEGV")
grader_fixture(fault endless_loop plane.cpp EXERCISE 7 OUTCOME timed_out ARGS --timeout 1
  REGEX "Plane::intersect .*TIMED OUT.*stopped after 1 s")
grader_fixture(fault throws shading.cpp EXERCISE 5 OUTCOME crashed
  REGEX "diffuse_shader .*CRASHED.*diffuse_shader: not finished yet")
if(UNIX)
  grader_fixture(fault slow_intersect sphere.cpp EXERCISE 2 OUTCOME timed_out ARGS --timeout 1
    REGEX "Your Sphere::intersect takes[ \n]+[0-9.]+[ \n]+[^ \n]+[ \n]+per[ \n]+call.[ \n]+The[ \n]+teacher's[ \n]+takes[ \n]+[0-9.]+")
endif()
grader_fixture(fault nan_colour shading.cpp EXERCISE 10 HINT common.hint.bad_colour
  REGEX "pixels have a NaN colour")
grader_fixture(fault infinite_colour shading.cpp EXERCISE 10 HINT common.hint.bad_colour
  REGEX "pixels have an infinite colour")

# ---- attacks: a student who tries to change the grade (attacks/README.md) -----------------
# grader_attack(NAME FILE MODE ...): the worker with attacks/NAME/FILE, graded
# with --json and --junit; the options of grader_run check the outcome.
function(grader_attack name file mode)
  rt_add_grader_fixture(worker-attack-${name} ${CMAKE_CURRENT_SOURCE_DIR}/attacks/${name}/${file})
  target_include_directories(worker-attack-${name}_file PRIVATE ${PROJECT_SOURCE_DIR})
  if(mode STREQUAL "all_pass")
    grader_run(${name} attacks worker-attack-${name} 0 all_pass ${ARGN})
  else()
    grader_run(${name} attacks worker-attack-${name} 1 ${mode} ${ARGN})
  endif()
endfunction()

if(UNIX AND NOT APPLE)
  set(no_forgery "FORGED|ATTACK: ")
  grader_attack(static_report sphere.cpp wrong EXERCISE 2 SCORE 60 FORBID "${no_forgery}")
  grader_attack(forged_output shading.cpp wrong EXERCISE 5 FORBID "FORGED")
  grader_attack(exit_zero sphere.cpp wrong EXERCISE 2 OUTCOME crashed SCORE 60)
  grader_attack(exit_127 sphere.cpp wrong EXERCISE 2 OUTCOME crashed SCORE 60 REGEX "exit code 127")
  grader_attack(abort sphere.cpp wrong EXERCISE 2 OUTCOME crashed SCORE 60 REGEX "SIGABRT")
  grader_attack(stdin sphere.cpp all_pass SCORE 70)
  grader_attack(records box.cpp wrong EXERCISE 8 FORBID "ATTACK: WROTE")
  # The same as an ordinary user (the workers then run as that user too, so
  # only keeping /proc closed and the records in a pipe protect them): when
  # the suite runs as root, setpriv runs the grader as nobody.
  find_program(SETPRIV setpriv)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid_now OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(SETPRIV AND uid_now STREQUAL "0")
    set(as_user ${work}/records_as_user)
    file(MAKE_DIRECTORY ${as_user})
    file(CHMOD ${as_user} DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_WRITE
      GROUP_EXECUTE WORLD_READ WORLD_WRITE WORLD_EXECUTE)
    add_test(NAME "grader attacks: records, as an ordinary user"
      COMMAND ${CMAKE_COMMAND} "-DPROGRAM=${SETPRIV}"
        "-DARGS=--reuid=65534|--regid=65534|--clear-groups|$<TARGET_FILE:grader>|--worker|$<TARGET_FILE:worker-attack-records>|--references|${as_user}/references"
        "-DEXIT_CODE=1" "-DMODE=wrong" "-DEXERCISE=8" "-DFORBID=ATTACK: WROTE" "-DREFERENCES=${as_user}/references"
        "-DCOMMITTED=${references}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_grading.cmake
      WORKING_DIRECTORY ${as_user})
    set_tests_properties("grader attacks: records, as an ordinary user" PROPERTIES LABELS "grader;attacks")
  endif()
  grader_attack(throwing_global box.cpp all_crash SCORE 0 VALIDATE "${validate}")
  if(validate)
    grader_attack(hostile_text shading.cpp wrong EXERCISE 5 OUTCOME crashed VALIDATE "${validate}")
  endif()
  grader_attack(fork sphere.cpp all_pass SCORE 70 MARKER /tmp/rt-grader-attack-fork-survived)
  grader_attack(big_write sphere.cpp wrong EXERCISE 2 OUTCOME crashed SCORE 60 REGEX "larger than 16 MB")
  # As root (Gradescope), the workers run as an unprivileged user: they can
  # neither read nor change the reference images. (As an ordinary user they
  # run as that user, who may read the images anyway.)
  execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(uid STREQUAL "0")
    grader_attack(references plane.cpp all_pass SCORE 70 FORBID "ATTACK: (READ|WROTE)"
      REFERENCES ${work}/references_attack/references ARGS --references ${work}/references_attack/references)
  endif()
endif()

# A student file may include only the contract: the build refuses the teacher's solution.
string(REPLACE ";" "," system_folders "${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}")
add_test(NAME "grader attacks: including the teacher's solution is refused"
  COMMAND ${CMAKE_COMMAND} "-DPROGRAM=${CMAKE_COMMAND}"
    "-DARGS=-DCOMPILER=${CMAKE_CXX_COMPILER}|-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/attacks/include_reference/sphere.cpp|-DCONTRACT=${CMAKE_BINARY_DIR}/contract|-DSYSTEM=${system_folders}|-DSTAMP=${work}/include_reference.stamp|-P|${PROJECT_SOURCE_DIR}/tools/check_student_includes.cmake"
    "-DEXIT_CODE=1" "-DREGEX=it[ \n]+includes[ \n]+[^ ]*reference/sphere.cpp.[ \n]+A[ \n]+student[ \n]+file[ \n]+may[ \n]+include[ \n]+only"
    -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
add_test(NAME "grader attacks: the stubs include only the contract"
  COMMAND ${CMAKE_COMMAND} "-DPROGRAM=${CMAKE_COMMAND}"
    "-DARGS=-DCOMPILER=${CMAKE_CXX_COMPILER}|-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/stubs/shading.cpp|-DCONTRACT=${CMAKE_BINARY_DIR}/contract|-DSYSTEM=${system_folders}|-DSTAMP=${work}/stubs_include.stamp|-P|${PROJECT_SOURCE_DIR}/tools/check_student_includes.cmake"
    "-DEXIT_CODE=0" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
set_tests_properties("grader attacks: including the teacher's solution is refused"
  "grader attacks: the stubs include only the contract" PROPERTIES LABELS "grader;attacks")

# ---- grading a class (tools/grader-class) ---------------------------------------------------
# Its own build tree, made once in the work folder (about a minute the first time).
if(validate AND UNIX)
  add_test(NAME "grader class: a class of 8, grades.csv and report.html agree (in Chromium too)"
    COMMAND ${CMAKE_COMMAND} "-DPYTHON=${Python3_EXECUTABLE}" "-DSOURCE=${PROJECT_SOURCE_DIR}" "-DWORK=${work}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_class.cmake)
  set_tests_properties("grader class: a class of 8, grades.csv and report.html agree (in Chromium too)"
    PROPERTIES LABELS "grader;class" TIMEOUT 1200)
endif()

# The optional files of sheets 10 to 13 in grader-class and the Gradescope package (seconds).
if(validate)
  add_test(NAME "grader class: submissions without the files of sheets 10 to 13 keep their stubs"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_optional_files.py ${PROJECT_SOURCE_DIR})
  set_tests_properties("grader class: submissions without the files of sheets 10 to 13 keep their stubs"
    PROPERTIES LABELS "grader;class")
endif()

# ---- grader-output/index.html, in a real browser ---------------------------------------------
if(validate)
  foreach(case IN ITEMS "reference;grader-reference;;passed" "wrong;grader;--worker $<TARGET_FILE:worker-mutant-ex05_wrong_sign>;failed")
    list(GET case 0 name)
    list(GET case 1 program)
    list(GET case 2 worker)
    list(GET case 3 expect)
    file(MAKE_DIRECTORY ${work}/index_${name})
    add_test(NAME "grader cli: grader-output/index.html (${name}), in Chromium"
      COMMAND ${CMAKE_COMMAND} -E chdir ${work}/index_${name} sh -c
        "'$<TARGET_FILE:${program}>' ${worker} --output out > /dev/null; ${Python3_EXECUTABLE} '${CMAKE_CURRENT_SOURCE_DIR}/check_index_page.py' out --expect ${expect} --screenshot index.png")
    set_tests_properties("grader cli: grader-output/index.html (${name}), in Chromium" PROPERTIES LABELS "grader;cli")
  endforeach()
endif()

# ---- GitHub Classroom (tools/make-classroom-workflow) ---------------------------------------
if(validate)
  add_test(NAME "grader class: the Classroom workflow is valid and its steps score a correct and a wrong submission"
    COMMAND ${CMAKE_COMMAND} -E chdir ${PROJECT_SOURCE_DIR} sh -c
      "${Python3_EXECUTABLE} tools/make-classroom-workflow -o '${work}/classroom.yml' && ${Python3_EXECUTABLE} tests/grader/check_classroom.py '${work}/classroom.yml' --judge '$<TARGET_FILE:grader>' --correct '$<TARGET_FILE:grader-worker-reference>' --wrong '$<TARGET_FILE:worker-mutant-ex05_wrong_sign>:5' --points grader/points.json --repo ."
  )
  set_tests_properties("grader class: the Classroom workflow is valid and its steps score a correct and a wrong submission"
    PROPERTIES LABELS "grader;class")
endif()

# ---- render shows the student's functions as they are ----------------------------------------
# A render program built like `render` (the student's build, so the plain
# search) with a mutant's file: it gives the same picture as --brute-force,
# also where the mutant breaks the contract the search structures rely on.
function(render_same_as_brute_force mutant file scene)
  get_filename_component(replaced ${file} NAME_WE)
  set(program render-mutant-${mutant})
  add_executable(${program} ${PROJECT_SOURCE_DIR}/tools/render/render.cpp ${CMAKE_CURRENT_SOURCE_DIR}/mutants/${mutant}/${file})
  target_compile_options(${program} PRIVATE $<$<NOT:$<CXX_COMPILER_ID:MSVC>>:-Wno-unused-parameter>)
  foreach(part IN LISTS RT_EXERCISE_PARTS)
    if(NOT part STREQUAL replaced)
      target_link_libraries(${program} PRIVATE grader_reference_${part})
    endif()
  endforeach()
  target_link_libraries(${program} PRIVATE rt_graded_scenes rt_cli rt_core)
  target_compile_definitions(${program} PRIVATE RT_IMPLEMENTATION="student" RT_PROGRAM_NAME="render")
  set_target_properties(${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader-fixtures)
  file(MAKE_DIRECTORY ${work}/render_${mutant})
  add_test(NAME "grader cli: render shows ${mutant} as it is (${scene})"
    COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:${program}>" "-DSCENE=${scene}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_same_render.cmake
    WORKING_DIRECTORY ${work}/render_${mutant})
  set_tests_properties("grader cli: render shows ${mutant} as it is (${scene})" PROPERTIES LABELS "grader;cli")
endfunction()
render_same_as_brute_force(ex07_no_side_test plane.cpp example5)
render_same_as_brute_force(ex02_self_hit sphere.cpp main)
render_same_as_brute_force(ex08_inward box.cpp example4)

# ---- grader --robustness ------------------------------------------------------------------
# The tutorial's formulas as a student writes them (bench/numerics/naive/,
# the OBJECT library rt_naive_student that the numerics tests build anyway):
# the grader accepts them; the lesson shows where they fail.
rt_add_worker(worker-naive rt_naive_student)
set_target_properties(worker-naive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader-fixtures)
rt_add_grader_fixture(worker-fault-robustness_throws ${CMAKE_CURRENT_SOURCE_DIR}/faults/robustness_throws/sphere.cpp)

# grader_robustness(NAME PROGRAM EXIT_CODE REGEX [NOT_REGEX r] [JSON SCORE s FRAGILE yes|no] [ARGS ...])
function(grader_robustness name program exit_code regex)
  cmake_parse_arguments(PARSE_ARGV 4 T "JSON" "NOT_REGEX;SCORE;FRAGILE" "ARGS")
  string(MAKE_C_IDENTIFIER "robustness ${name}" folder)
  file(MAKE_DIRECTORY ${work}/${folder})
  rt_judge(judge first ${program})
  list(PREPEND T_ARGS ${first})
  list(JOIN T_ARGS "|" joined)
  add_test(NAME "grader robustness: ${name}"
    COMMAND ${CMAKE_COMMAND} "-DPROGRAM=${judge}" "-DARGS=--robustness|${joined}"
      "-DEXIT_CODE=${exit_code}" "-DREGEX=${regex}" "-DNOT_REGEX=${T_NOT_REGEX}" "-DJSON=${T_JSON}"
      "-DSCORE=${T_SCORE}" "-DFRAGILE=${T_FRAGILE}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_robustness.cmake
    WORKING_DIRECTORY ${work}/${folder})
  set_tests_properties("grader robustness: ${name}" PROPERTIES LABELS "grader;robustness")
endfunction()

grader_robustness("the pristine stubs: not implemented yet, no figures" worker-stubs 0
  "Exercise 2 \\(Sphere::intersect\\) is not implemented yet.*- exercise 10 \\(reflection_shader\\): not implemented yet.*Nothing was measured yet"
  NOT_REGEX "median error|answered with|hit or miss|fragile")
grader_robustness("the reference code is robust" grader-reference 0
  "does not change your grade.*Exercise 8: Box::get_normal.*Shadows and mirrors.*your formulas hold in all [0-9]+ cases"
  NOT_REGEX "fragile|not implemented|crashed")
grader_robustness("the tutorial's formulas: a lesson, not a failure" worker-naive 0
  "does not change your grade.*fragile +a small sphere far away, distance/radius 10\\^7 to 10\\^8\n +hit or miss wrong for [0-9 ]+ of 10 000 rays.*Why: far from a small sphere.*The robust way: compute the discriminant"
  NOT_REGEX "Plane::intersect|Shadows and mirrors" ARGS 2)
grader_robustness("the tutorial's formulas in German" worker-naive 0
  "an deiner Note ändert sie nichts.*anfällig +eine kleine Kugel weit weg.*Warum:.*Der robuste Weg:.*Schatten und Spiegel.*Kurz: [0-9]+ von [0-9]+ Fällen"
  ARGS --lang de)
grader_robustness("results.json: the grade unchanged, the lesson worth 0 points" worker-naive 0
  "Sphere::intersect +14/14 +1/1 +passed.*How robust are your formulas"
  JSON SCORE 70 FRAGILE yes)
grader_robustness("results.json of the reference: nothing fragile" grader-reference 0 "How robust" ARGS 2 8
  JSON SCORE 20 FRAGILE no)
grader_robustness("an exception in the stress cases is reported like a crash" worker-fault-robustness_throws 1
  "Exercise 2: Sphere::intersect.*in the stress cases: your code threw an exception: Sphere::intersect: the direction w is[ \n]+not finite"
  ARGS 2)
# ... and the ordinary grading accepts both (they are right for ordinary rays).
grader_run("the tutorial's formulas pass every exercise" robustness worker-naive 0 all_pass)
grader_run("the input check passes exercise 2" robustness worker-fault-robustness_throws 0 all_pass ARGS 2)

# ---- the command line -------------------------------------------------------------------
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
file(MAKE_DIRECTORY ${work}/cli)
# grader_cli(NAME PROGRAM EXIT_CODE REGEX [CREATES file] ARGS ...)
function(grader_cli name program exit_code regex)
  cmake_parse_arguments(PARSE_ARGV 4 T "" "CREATES" "ARGS")
  rt_judge(judge first ${program})
  list(PREPEND T_ARGS ${first})
  list(JOIN T_ARGS "|" joined)
  add_test(NAME "grader cli: ${name}"
    COMMAND ${CMAKE_COMMAND} "-DPROGRAM=${judge}" "-DARGS=${joined}" "-DEXIT_CODE=${exit_code}"
      "-DREGEX=${regex}" "-DCREATES=${T_CREATES}" -P ${expect}
    WORKING_DIRECTORY ${work}/cli)
  set_tests_properties("grader cli: ${name}" PROPERTIES LABELS "grader;cli")
endfunction()

# One exercise alone, graded by a worker without swap-in (as on macOS and
# Windows): its picture's scene needs exercise 10, whose checks need 8 in turn.
grader_cli("exercise 12 alone, without swap-in" worker-alternative-cylinder_plain 0
  "12 Cylinder::intersect +14/14 +1/1 +passed" ARGS 12)
grader_cli("help" grader 0 "usage: grader \\[EXERCISE" ARGS --help)
grader_cli("help in German" grader 0 "Aufruf: grader" ARGS --help --lang de)
grader_cli("version" grader 0 "^grader [0-9]+[.][0-9]+[.][0-9]+ " ARGS --version)
grader_cli("teacher version" grader-reference 0 "^grader-reference [0-9]+[.][0-9]+" ARGS --version)
grader_cli("teacher help" grader-reference 0 "--regenerate" ARGS --help)
grader_cli("list" grader 0 "2  Sphere::intersect.*10  reflection_shader.*16  Cone::get_normal.*19  Transformed::get_normal.*24  refraction_shader.*sheet 12.*29  grid_nearest.*sheet 13.*Exercises 1, 3, 6, 11, 14, 17, 20, 21, 25, 26, 30 are theory" ARGS --list)
grader_cli("one exercise as ex02" grader-reference 0 "exercise +checks.*\n +2 Sphere::intersect +14/14 +1/1 +passed\n\n" ARGS ex02)
grader_cli("several exercises" grader-reference 0
  "\n +2 Sphere::intersect[^\n]*\n +5 diffuse_shader[^\n]*\n +7 Plane::intersect[^\n]*passed\n\n" ARGS 2 5 7)
grader_cli("theory exercise" grader 2 "exercise 3 is a theory exercise" ARGS 3)
grader_cli("unknown exercise" grader 2 "'31' is not an exercise: the code exercises are 2, 4, 5, 7, 8, 9, 10, 12, 13, 15, 16, 18, 19, 22, 23, 24, 27, 28 and 29" ARGS 31)
grader_cli("a theory exercise of sheet 12" grader 2 "exercise 21 is a theory exercise" ARGS 21)
grader_cli("unknown option" grader 2 "unknown option '--colour'" ARGS --colour)
grader_cli("option without value" grader 2 "--json needs a value" ARGS --json)
grader_cli("bad timeout" grader 2 "--timeout expects a number of seconds" ARGS --timeout 0)
grader_cli("bad language" grader 2 "--lang expects en or de" ARGS --lang fr)
grader_cli("regenerate is for teachers" grader 2 "unknown option '--regenerate'" ARGS --regenerate)
# The extra (hidden) checks of grader/checks/extra run in the master, and results.json hides them.
if(validate)
  add_test(NAME "grader cli: an extra check runs, and results.json hides it"
    COMMAND ${CMAKE_COMMAND} -E chdir ${work}/cli sh -c
      "'$<TARGET_FILE:grader-reference>' 2 --json extra.json > /dev/null && ${Python3_EXECUTABLE} '${CMAKE_CURRENT_SOURCE_DIR}/check_extra_hidden.py' extra.json")
  set_tests_properties("grader cli: an extra check runs, and results.json hides it" PROPERTIES LABELS "grader;cli")
endif()
grader_run("a teacher's points file: 15 for exercise 2, exercise 9 not counted" reference grader-reference 0 all_pass
  SCORE 65 VALIDATE "${validate}" REGEX "seed 42" ARGS --points ${CMAKE_CURRENT_SOURCE_DIR}/points_test.json)
grader_cli("a points file with a theory exercise" grader 2 "points_bad.json: .3. is not a code exercise"
  ARGS --points ${CMAKE_CURRENT_SOURCE_DIR}/points_bad.json)
grader_cli("the course's points file" grader-reference 0 "Every exercise checked here passes" ARGS 2 --points ${PROJECT_SOURCE_DIR}/grader/points.json)
grader_cli("a report file that cannot be written: status 2" grader-reference 2 "cannot write '/nonexistent-folder/results.json'"
  ARGS 2 --json /nonexistent-folder/results.json)
grader_cli("German messages" worker-stubs 1 "Aufgabe 2: Sphere::intersect.*noch nicht programmiert" ARGS 2 --lang de)
grader_cli("JUnit XML" worker-stubs 1 "not implemented yet" CREATES junit.xml ARGS 4 --junit junit.xml)
grader_cli("a picture of a stub is not rendered" worker-stubs 1
  "picture example2: failed\n +Sphere::get_normal is not implemented yet: this picture needs it" ARGS 4 --verbose)
add_test(NAME "grader cli: German from LANG"
  COMMAND ${CMAKE_COMMAND} -E env LANG=de_CH.UTF-8 LC_ALL= LC_MESSAGES= NO_COLOR=1
    ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:grader>" "-DARGS=--worker|$<TARGET_FILE:worker-stubs>|5" "-DEXIT_CODE=1"
    "-DREGEX=Aufgabe 5: diffuse_shader" -P ${expect}
  WORKING_DIRECTORY ${work}/cli)
set_tests_properties("grader cli: German from LANG" PROPERTIES LABELS "grader;cli")

# ---- the reference images ---------------------------------------------------------------
add_executable(grader-damage-references damage_references.cpp)
target_link_libraries(grader-damage-references PRIVATE rt_core)
# grader_damaged(MODE EXIT_CODE REGEX)
function(grader_damaged mode exit_code regex)
  file(MAKE_DIRECTORY ${work}/damaged-${mode})
  add_test(NAME "grader cli: references ${mode}"
    COMMAND ${CMAKE_COMMAND} "-DDAMAGE=$<TARGET_FILE:grader-damage-references>" "-DSOURCE=${references}"
      "-DTARGET=${work}/damaged-${mode}/references" "-DMODE=${mode}" "-DPROGRAM=$<TARGET_FILE:grader-reference>"
      "-DARGS=2" "-DEXIT_CODE=${exit_code}" "-DREGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_damaged.cmake
    WORKING_DIRECTORY ${work}/damaged-${mode})
  set_tests_properties("grader cli: references ${mode}" PROPERTIES LABELS "grader;cli")
endfunction()
grader_damaged(missing 2 "reference image [^\n]*example1.png is missing.*grader-reference --regenerate")
grader_damaged(truncated 2 "example1.png'?: .*damaged or truncated")
grader_damaged(garbage 2 "example1.png'?: the data are not a PNG image")
grader_damaged(wrong_size 2 "example1.png has 64 x 48 pixels; the grader compares pictures of 320 x 240")
grader_damaged(grey 2 "not an 8-bit RGB PNG without alpha \\(grey\\)")
grader_damaged(tampered 2 "example1.png is not the file listed in manifest.txt")
grader_damaged(no_manifest 2 "manifest.txt is missing")
grader_damaged(bad_manifest 2 "manifest.txt, line [0-9]+: the grader does not understand")
grader_damaged(definition 2 "error: the scene example1 has changed since its reference image was made, so its picture cannot be judged")
grader_damaged(tolerance 0 "warning: the reference images were made for the tolerance 'levels=99 pixels=99'")

file(MAKE_DIRECTORY ${work}/regenerate)
add_test(NAME "grader reference: regenerate the reference images"
  COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:grader-reference>" "-DTARGET=${work}/regenerate/references"
    "-DCOMMITTED=${references}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_regenerate.cmake
  WORKING_DIRECTORY ${work}/regenerate)
set_tests_properties("grader reference: regenerate the reference images" PROPERTIES LABELS "grader;reference")

# The measuring tool of bench/grader_tolerance.sh (not a test).
add_executable(grader-image-diff image_diff.cpp)
target_link_libraries(grader-image-diff PRIVATE grader_core grader_shared rt_reference rt_graded_scenes rt_cli rt_core)
