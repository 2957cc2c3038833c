# The grader: checks the student's exercises (doctest suites ex02, ex04, ...
# run in child processes) and compares their pictures with the reference
# images in references/.
#
#   grader             built with STUDENT_DIR (the student's code)
#   grader-reference   built with reference/; --regenerate makes the reference images
#
# Everything but main() is compiled once into grader_core, an OBJECT library:
# the self-tests link it into one grader per test fixture. (A static library
# would not do: the linker would drop the check files, which nothing calls by
# name; doctest finds them through static registration.)
find_package(doctest REQUIRED)

add_library(grader_core OBJECT
  catalogue.cpp messages.cpp exercises.cpp sha256.cpp
  check_support.cpp
  checks/ex02_sphere_intersect.cpp checks/ex04_sphere_normal.cpp checks/ex05_diffuse_shader.cpp
  checks/ex07_plane_intersect.cpp checks/ex08_box_normal.cpp checks/ex09_reflected_direction.cpp
  checks/ex10_reflection_shader.cpp
  child.cpp child_support.cpp doctest_main.cpp protocol.cpp process.cpp render_check.cpp
  robustness.cpp lesson.cpp
  grading.cpp image_compare.cpp references.cpp report.cpp report_files.cpp
  options.cpp program.cpp teacher.cpp)
# rt_stress: the numerical stress cases of grader --robustness (it links no
# implementation: the grader program's own one is measured).
target_link_libraries(grader_core PUBLIC rt_stress rt_core rt_cli doctest::doctest)
target_compile_definitions(grader_core
  PUBLIC
    DOCTEST_CONFIG_NO_POSIX_SIGNALS  # a crash must end the child: the grader reports it
    DOCTEST_CONFIG_NO_WINDOWS_SEH
  PRIVATE
    RT_GRADER_REFERENCES="${CMAKE_CURRENT_SOURCE_DIR}/references")

add_library(grader_main OBJECT main.cpp)
target_include_directories(grader_main PRIVATE ${PROJECT_SOURCE_DIR})
add_library(grader_main_teacher OBJECT main.cpp)
target_include_directories(grader_main_teacher PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(grader_main_teacher PRIVATE RT_GRADER_TEACHER=1)

# The reference solution file by file, so that a test fixture can replace one file.
foreach(file IN ITEMS sphere plane box shading)
  add_library(grader_reference_${file} OBJECT ${PROJECT_SOURCE_DIR}/reference/${file}.cpp)
  target_link_libraries(grader_reference_${file} PUBLIC rt_core)
endforeach()

# rt_grader_link(TARGET [TEACHER]): what every grader program links.
function(rt_grader_link target)
  if(ARGN STREQUAL "TEACHER")
    target_link_libraries(${target} PRIVATE grader_main_teacher)
  else()
    target_link_libraries(${target} PRIVATE grader_main)
  endif()
  target_link_libraries(${target} PRIVATE grader_core rt_scenes rt_cli rt_core)
endfunction()

add_executable(grader)
target_link_libraries(grader PRIVATE rt_student)
rt_grader_link(grader)

add_executable(grader-reference)
target_link_libraries(grader-reference PRIVATE rt_reference)
rt_grader_link(grader-reference TEACHER)

# rt_add_grader_fixture(NAME FILE): a grader whose one exercise file FILE
# (sphere.cpp, plane.cpp, box.cpp or shading.cpp by its name) replaces the
# reference's; the other three come from reference/.
function(rt_add_grader_fixture name file)
  get_filename_component(replaced ${file} NAME_WE)
  add_executable(${name} ${file})
  if(NOT MSVC)
    target_compile_options(${name} PRIVATE -Wno-unused-parameter)
  endif()
  foreach(part IN ITEMS sphere plane box shading)
    if(NOT part STREQUAL replaced)
      target_link_libraries(${name} PRIVATE grader_reference_${part})
    endif()
  endforeach()
  rt_grader_link(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader-fixtures)
endfunction()

if(RT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/grader ${CMAKE_BINARY_DIR}/tests/grader)
endif()
