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
find_package(nlohmann_json 3 REQUIRED)

# The numerical stress cases of grader --robustness (rt_stress).
add_subdirectory(robustness/stress)

# The digest of the references' manifest when the grader was configured
# (again after every change of the manifest): the judge refuses references
# that differ from it, so that they cannot be swapped between two runs.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/references/manifest.txt)
file(SHA256 ${CMAKE_CURRENT_SOURCE_DIR}/references/manifest.txt RT_MANIFEST_SHA256)

# What judge and worker both use: the records and frames that cross between
# them, the checked render, and text made safe for reports.
add_library(grader_shared OBJECT
  children/protocol.cpp images/render_check.cpp robustness/robustness_records.cpp report/utf8.cpp
  worker/wire.cpp worker/render_answer.cpp)
target_link_libraries(grader_shared PUBLIC rt_stress rt_core)

# A package's extra checks (grader/checks/extra/: hidden checks that only the
# teacher's package carries, never a student edition), compiled in where present.
file(GLOB RT_EXTRA_CHECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/checks/extra/*.cpp)

# The grading run as a pipeline: plan (options, exercises) -> run
# (children/, worker/) -> judge (checks/, images/, grading, scoring) ->
# report (report/, messages/); robustness/ is the lesson beside it.
add_library(grader_core OBJECT
  options.cpp program.cpp exercises.cpp grading.cpp scoring.cpp teacher.cpp doctest_main.cpp
  children/child.cpp children/child_support.cpp children/process.cpp children/process_names.cpp
  worker/link.cpp worker/worker_process_posix.cpp worker/worker_process_windows.cpp
  checks/check_support.cpp
  checks/ex02_sphere_intersect.cpp checks/ex04_sphere_normal.cpp checks/ex05_diffuse_shader.cpp
  checks/ex07_plane_intersect.cpp checks/ex08_box_normal.cpp checks/ex09_reflected_direction.cpp
  checks/ex10_reflection_shader.cpp checks/ex12_cylinder_intersect.cpp checks/ex13_cylinder_normal.cpp
  checks/ex15_cone_intersect.cpp checks/ex16_cone_normal.cpp checks/ex18_transformed_ray.cpp
  checks/ex19_transformed_normal.cpp checks/ex22_refracted_direction.cpp checks/ex23_reflectance.cpp
  checks/ex24_refraction_shader.cpp checks/ex27_cell_of.cpp checks/ex28_fill_grid.cpp checks/ex29_grid_nearest.cpp
  images/image_compare.cpp images/references.cpp images/sha256.cpp
  messages/catalogue.cpp messages/messages.cpp
  report/report.cpp report/report_files.cpp report/index_page.cpp
  robustness/robustness.cpp robustness/lesson.cpp
  ${RT_EXTRA_CHECKS})
# rt_stress: the numerical stress cases of grader --robustness (the judge
# only reads their names and verdicts; the cases run in a worker).
target_link_libraries(grader_core PUBLIC grader_shared rt_stress rt_core rt_cli doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(grader_core
  PUBLIC
    DOCTEST_CONFIG_NO_POSIX_SIGNALS  # the checks run no student code: nothing to catch
    DOCTEST_CONFIG_NO_WINDOWS_SEH
  PRIVATE
    RT_GRADER_REFERENCES="${CMAKE_CURRENT_SOURCE_DIR}/references"
    RT_MANIFEST_SHA256="${RT_MANIFEST_SHA256}"
    RT_STUDENT_FOLDER="${RT_STUDENT_PATH}"
    RT_REFERENCE_FOLDER="${PROJECT_SOURCE_DIR}/reference")

# The judge's stand-ins for the exercise functions: each call goes to a worker.
add_library(grader_proxy OBJECT worker/proxy.cpp)
target_link_libraries(grader_proxy PUBLIC rt_core)

add_library(grader_main OBJECT main.cpp)
target_include_directories(grader_main PRIVATE ${PROJECT_SOURCE_DIR})
add_library(grader_main_teacher OBJECT main.cpp)
target_include_directories(grader_main_teacher PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(grader_main_teacher PRIVATE RT_GRADER_TEACHER=1)

add_executable(grader)
target_link_libraries(grader PRIVATE grader_main grader_core grader_shared grader_proxy rt_graded_scenes rt_cli rt_core)
if(RT_HAVE_REFERENCE)
  add_executable(grader-reference)
  target_link_libraries(grader-reference PRIVATE grader_main_teacher grader_core grader_shared grader_proxy rt_graded_scenes rt_cli rt_core)
endif()

# ---- workers -----------------------------------------------------------------------
add_library(grader_worker_main OBJECT worker/main.cpp worker/serve.cpp worker/modes.cpp worker/channel.cpp)
target_link_libraries(grader_worker_main PUBLIC grader_shared rt_core)

# rt_add_worker(NAME IMPLEMENTATION...): a worker linked with these OBJECT
# libraries of the contract's definitions.
function(rt_add_worker name)
  add_executable(${name})
  target_link_libraries(${name} PRIVATE grader_worker_main grader_shared ${ARGN} rt_graded_scenes rt_stress rt_core)
endfunction()
rt_add_worker(grader-worker rt_student)
# The judge starts the worker it was built with.
add_dependencies(grader grader-worker)
if(RT_HAVE_REFERENCE)
  rt_add_worker(grader-worker-reference rt_reference)
  add_dependencies(grader-reference grader-worker-reference)
endif()

# ---- swap-in workers (Linux: ELF objects, objcopy and nm) ------------------------------
# grader-worker-swap-N judges exercise N with the teacher's code for every
# other function (tools/weaken_for_swap_in.cmake), so that a mistake in
# exercise M does not cost points in N as well: the judge uses it for the
# checks of N that need another exercise which does not pass (the pictures,
# and exercise 10's unit checks). Elsewhere those checks are left out of N's
# score, and the report says so.
set(RT_SWAP_IN OFF)
if(RT_HAVE_REFERENCE AND CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_OBJCOPY AND CMAKE_NM AND NOT MSVC)
  set(RT_SWAP_IN ON)
endif()
# rt_add_swap_workers(WORKER SOURCES...): the swap-in workers WORKER-swap-N
# (N = every code exercise) of a worker whose exercise files are SOURCES.
function(rt_add_swap_workers worker)
  # The student's side once more, without optimisation: every call to an
  # exercise function stays a call of its symbol.
  add_library(${worker}_unoptimised OBJECT ${ARGN})
  target_include_directories(${worker}_unoptimised PRIVATE ${CMAKE_BINARY_DIR}/contract)
  target_compile_options(${worker}_unoptimised PRIVATE -O0 -fno-inline -Wno-unused-parameter)
  if(TARGET rt_student_includes)
    add_dependencies(${worker}_unoptimised rt_student_includes)
  endif()
  if(worker STREQUAL "grader-worker")
    target_precompile_headers(${worker}_unoptimised PRIVATE ${RT_STUDENT_PRECOMPILED})
  endif()
  # Exercise number and the mangled name of its function (the Itanium ABI of GCC and Clang).
  set(swap_symbols
    2 _ZNK2rt6Sphere9intersectERKNS_4Vec3ES3_
    4 _ZNK2rt6Sphere10get_normalERKNS_4Vec3E
    5 _ZN2rt14diffuse_shaderERKNS_4Vec3ES2_
    7 _ZNK2rt5Plane9intersectERKNS_4Vec3ES3_
    8 _ZNK2rt3Box10get_normalERKNS_4Vec3E
    9 _ZN2rt19reflected_directionERKNS_4Vec3ES2_
    10 _ZN2rt17reflection_shaderERKNS_4Vec3ES2_S2_RKNS_5SceneEi
    12 _ZNK2rt8Cylinder9intersectERKNS_4Vec3ES3_
    13 _ZNK2rt8Cylinder10get_normalERKNS_4Vec3E
    15 _ZNK2rt4Cone9intersectERKNS_4Vec3ES3_
    16 _ZNK2rt4Cone10get_normalERKNS_4Vec3E
    18 _ZNK2rt11Transformed9intersectERKNS_4Vec3ES3_
    19 _ZNK2rt11Transformed10get_normalERKNS_4Vec3E
    22 _ZN2rt19refracted_directionERKNS_4Vec3ES2_d
    23 _ZN2rt11reflectanceEdd
    24 _ZN2rt17refraction_shaderERKNS_4Vec3ES2_S2_RKNS_11SceneObjectERKNS_5SceneEi
    27 _ZN2rt7cell_ofERKNS_4GridERKNS_4Vec3E
    28 _ZN2rt9fill_gridERNS_4GridERKNS_5SceneE
    29 _ZN2rt12grid_nearestERKNS_4GridERKNS_5SceneERKNS_4Vec3ES8_)
  # One object per exercise file, K = 0 .. last.
  list(LENGTH RT_EXERCISE_FILES file_count)
  math(EXPR last "${file_count} - 1")
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${worker}-swap)
  set(all_objects "")
  set(pairs "")
  set(numbers "")
  while(swap_symbols)
    list(POP_FRONT swap_symbols number symbol)
    list(APPEND numbers ${number})
    list(APPEND pairs "${number}=${symbol}")
    foreach(kind IN ITEMS student teacher)
      foreach(k RANGE ${last})
        list(APPEND all_objects ${out}/${number}/${kind}-${k}.o)
      endforeach()
    endforeach()
  endwhile()
  # One command makes the objects of all of them (nm once per object).
  list(JOIN pairs "|" keep)
  add_custom_command(OUTPUT ${all_objects}
    COMMAND ${CMAKE_COMMAND} -DOBJCOPY=${CMAKE_OBJCOPY} -DNM=${CMAKE_NM} "-DKEEP=${keep}"
      "-DSTUDENT=$<JOIN:$<TARGET_OBJECTS:${worker}_unoptimised>,|>"
      "-DTEACHER=$<JOIN:$<TARGET_OBJECTS:rt_reference_unoptimised>,|>"
      -DOUT=${out} -P ${PROJECT_SOURCE_DIR}/tools/weaken_for_swap_in.cmake
    DEPENDS ${worker}_unoptimised rt_reference_unoptimised $<TARGET_OBJECTS:${worker}_unoptimised>
      $<TARGET_OBJECTS:rt_reference_unoptimised> ${PROJECT_SOURCE_DIR}/tools/weaken_for_swap_in.cmake
    VERBATIM)
  set_source_files_properties(${all_objects} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  get_target_property(folder ${worker} RUNTIME_OUTPUT_DIRECTORY)
  foreach(number IN LISTS numbers)
    set(objects "")
    foreach(kind IN ITEMS student teacher)
      foreach(k RANGE ${last})
        list(APPEND objects ${out}/${number}/${kind}-${k}.o)
      endforeach()
    endforeach()
    add_executable(${worker}-swap-${number} ${objects})
    target_link_libraries(${worker}-swap-${number} PRIVATE grader_worker_main grader_shared rt_graded_scenes rt_stress rt_core)
    if(folder)
      set_target_properties(${worker}-swap-${number} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${folder})
    endif()
    add_dependencies(${worker} ${worker}-swap-${number})
  endforeach()
endfunction()

if(RT_SWAP_IN)
  add_library(rt_reference_unoptimised OBJECT ${RT_REFERENCE_SOURCES})
  target_link_libraries(rt_reference_unoptimised PUBLIC rt_core)
  target_compile_options(rt_reference_unoptimised PRIVATE -O0 -fno-inline)
  rt_add_swap_workers(grader-worker ${RT_STUDENT_SOURCES})
endif()

# The reference solution file by file, so that a test fixture can replace one file.
if(RT_HAVE_REFERENCE)
  foreach(file IN LISTS RT_EXERCISE_PARTS)
    add_library(grader_reference_${file} OBJECT ${PROJECT_SOURCE_DIR}/reference/${file}.cpp)
    target_link_libraries(grader_reference_${file} PUBLIC rt_core)
  endforeach()
endif()

# rt_add_grader_fixture(NAME FILE): a worker whose one exercise file FILE
# (sphere.cpp, plane.cpp, box.cpp, shading.cpp, cylinder.cpp, cone.cpp, transformed.cpp or glass.cpp by
# its name) replaces the reference's; the others come from reference/. The self-tests grade
# it with `grader --worker` it.
function(rt_add_grader_fixture name file)
  cmake_parse_arguments(PARSE_ARGV 2 F "SWAP" "" "")
  get_filename_component(replaced ${file} NAME_WE)
  add_library(${name}_file OBJECT ${file})
  target_link_libraries(${name}_file PUBLIC rt_core)
  if(NOT MSVC)
    target_compile_options(${name}_file PRIVATE -Wno-unused-parameter)
  endif()
  set(parts ${name}_file)
  foreach(part IN LISTS RT_EXERCISE_PARTS)
    if(NOT part STREQUAL replaced)
      list(APPEND parts grader_reference_${part})
    endif()
  endforeach()
  rt_add_worker(${name} ${parts})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/grader-fixtures)
  if(F_SWAP AND RT_SWAP_IN)  # its swap-in workers too
    set(sources ${file})
    foreach(part IN LISTS RT_EXERCISE_PARTS)
      if(NOT part STREQUAL replaced)
        list(APPEND sources ${PROJECT_SOURCE_DIR}/reference/${part}.cpp)
      endif()
    endforeach()
    rt_add_swap_workers(${name} ${sources})
    # Test code may include shared pieces of the test folder (given_shader.inc, ...).
    target_include_directories(${name}_unoptimised PRIVATE ${PROJECT_SOURCE_DIR})
  endif()
endfunction()

if(RT_BUILD_TESTS AND RT_HAVE_REFERENCE)
  enable_testing()
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/grader ${CMAKE_BINARY_DIR}/tests/grader)
endif()
