# The grader: a judge that holds no student code, and workers that do.
#
#   grader                   the judge: plans, runs the checks (doctest suites
#                            ex02, ex04, ... in child processes of its own),
#                            compares the pictures with references/, scores and
#                            writes every report. Its definitions of the
#                            exercise functions (worker/proxy.cpp) send each
#                            call to a worker.
#   grader-worker            the student's code (STUDENT_DIR) and nothing that
#                            judges: it answers calls, renders scenes and runs
#                            the stress cases; everything it says is checked.
#   grader-reference         the judge for the teacher (also --regenerate),
#   grader-worker-reference  with the teacher's code (reference/).
#
# The judge's parts are compiled once into grader_core, an OBJECT library:
# the self-tests link it too. (A static library would not do: the linker
# would drop the check files, which nothing calls by name; doctest finds
# them through static registration.)
find_package(doctest REQUIRED)

# What judge and worker both use: the records and frames that cross between
# them, the checked render, and text made safe for reports.
add_library(grader_shared OBJECT
  protocol.cpp render_check.cpp robustness_records.cpp utf8.cpp
  worker/wire.cpp worker/render_answer.cpp)
target_link_libraries(grader_shared PUBLIC rt_stress rt_core)

add_library(grader_core OBJECT
  catalogue.cpp messages.cpp exercises.cpp sha256.cpp
  check_support.cpp
  checks/ex02_sphere_intersect.cpp checks/ex04_sphere_normal.cpp checks/ex05_diffuse_shader.cpp
  checks/ex07_plane_intersect.cpp checks/ex08_box_normal.cpp checks/ex09_reflected_direction.cpp
  checks/ex10_reflection_shader.cpp
  child.cpp child_support.cpp doctest_main.cpp process.cpp
  worker/link.cpp worker/worker_process.cpp
  robustness.cpp lesson.cpp
  grading.cpp image_compare.cpp references.cpp report.cpp report_files.cpp
  options.cpp program.cpp teacher.cpp)
# rt_stress: the numerical stress cases of grader --robustness (the judge
# only reads their names and verdicts; the cases run in a worker).
target_link_libraries(grader_core PUBLIC grader_shared rt_stress rt_core rt_cli doctest::doctest)
target_compile_definitions(grader_core
  PUBLIC
    DOCTEST_CONFIG_NO_POSIX_SIGNALS  # the checks run no student code: nothing to catch
    DOCTEST_CONFIG_NO_WINDOWS_SEH
  PRIVATE
    RT_GRADER_REFERENCES="${CMAKE_CURRENT_SOURCE_DIR}/references")

# The judge's stand-ins for the exercise functions: each call goes to a worker.
add_library(grader_proxy OBJECT worker/proxy.cpp)
target_link_libraries(grader_proxy PUBLIC rt_core)

add_library(grader_main OBJECT main.cpp)
target_include_directories(grader_main PRIVATE ${PROJECT_SOURCE_DIR})
add_library(grader_main_teacher OBJECT main.cpp)
target_include_directories(grader_main_teacher PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(grader_main_teacher PRIVATE RT_GRADER_TEACHER=1)

add_executable(grader)
target_link_libraries(grader PRIVATE grader_main grader_core grader_shared grader_proxy rt_scenes rt_cli rt_core)
add_executable(grader-reference)
target_link_libraries(grader-reference PRIVATE grader_main_teacher grader_core grader_shared grader_proxy rt_scenes rt_cli rt_core)

# ---- workers -----------------------------------------------------------------------
add_library(grader_worker_main OBJECT worker/main.cpp worker/serve.cpp worker/modes.cpp worker/channel.cpp)
target_link_libraries(grader_worker_main PUBLIC grader_shared rt_core)

# rt_add_worker(NAME IMPLEMENTATION...): a worker linked with these OBJECT
# libraries of the contract's definitions.
function(rt_add_worker name)
  add_executable(${name})
  target_link_libraries(${name} PRIVATE grader_worker_main grader_shared ${ARGN} rt_scenes rt_stress rt_core)
endfunction()
rt_add_worker(grader-worker rt_student)
rt_add_worker(grader-worker-reference rt_reference)
# The judge starts the worker it was built with.
add_dependencies(grader grader-worker)
add_dependencies(grader-reference grader-worker-reference)

# The reference solution file by file, so that a test fixture can replace one file.
foreach(file IN ITEMS sphere plane box shading)
  add_library(grader_reference_${file} OBJECT ${PROJECT_SOURCE_DIR}/reference/${file}.cpp)
  target_link_libraries(grader_reference_${file} PUBLIC rt_core)
endforeach()

# rt_add_grader_fixture(NAME FILE): a worker whose one exercise file FILE
# (sphere.cpp, plane.cpp, box.cpp or shading.cpp by its name) replaces the
# reference's; the other three come from reference/. The self-tests grade
# it with `grader --worker` it.
function(rt_add_grader_fixture name file)
  get_filename_component(replaced ${file} NAME_WE)
  add_library(${name}_file OBJECT ${file})
  target_link_libraries(${name}_file PUBLIC rt_core)
  if(NOT MSVC)
    target_compile_options(${name}_file PRIVATE -Wno-unused-parameter)
  endif()
  set(parts ${name}_file)
  foreach(part IN ITEMS sphere plane box shading)
    if(NOT part STREQUAL replaced)
      list(APPEND parts grader_reference_${part})
    endif()
  endforeach()
  rt_add_worker(${name} ${parts})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader-fixtures)
endfunction()

if(RT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/grader ${CMAKE_BINARY_DIR}/tests/grader)
endif()
