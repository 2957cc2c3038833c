# The C++ ray tracer of the course "Raytracing und Vektorgeometrie".
#
#   core/        the engine (vectors, camera, renderer, nearest obstacle, PNG)
#   reference/   the teacher's objects and shaders
#   student/     the same functions with the exercises left open
#   exercises/   the sheets and the scenes (every .cpp in exercises/scenes/)
#
# Every program that renders links the core with one of the two
# implementations: `render` uses STUDENT_DIR, `render-reference` reference/.
cmake_minimum_required(VERSION 3.25)
project(raytracer VERSION 1.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # images render fast by default
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# A STRING, not a PATH: CMake would turn an untyped relative -DSTUDENT_DIR=dir
# into one relative to the folder cmake was started in, a typed
# -DSTUDENT_DIR:PATH=dir not. As a string both mean the same: relative to
# this project's folder.
set(STUDENT_DIR "student" CACHE STRING
    "Folder with the student's sphere.cpp, plane.cpp, box.cpp, shading.cpp (absolute, or relative to the project folder)")
option(RT_BUILD_TESTS "Build the test suite" ON)
option(RT_SANITIZE "Build everything with AddressSanitizer and UBSan (tools/sanitize.sh)" OFF)
option(RT_FUZZ "Build the libFuzzer targets in fuzz/ (Clang only; tools/fuzz.sh)" OFF)
option(RT_BUILD_BENCH "Build the benchmark programs in bench/" ON)
option(RT_EXERCISE_TESTS "One CTest test per code exercise (grader N): the student preset's tests" OFF)

# Every program says its version (--version) and the grader writes it into its reports.
add_compile_definitions(RT_VERSION="${PROJECT_VERSION}")

# ---- compiler settings -------------------------------------------------------
if(MSVC)
  add_compile_options(/W4 /permissive- /fp:precise /utf-8)
else()
  add_compile_options(
    -Wall -Wextra        # the usual warnings
    -ffp-contract=off)   # no fused multiply-add: the same image on x86, ARM, GCC and Clang
endif()

if(RT_SANITIZE AND NOT MSVC)
  # Every error stops the program, so that a test that meets one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies (packages, never copied sources) ----------------------------
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)  # comes with libpng; compresses the PNG data stb writes
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb
          DOC "Folder holding stb_image_write.h (Debian: libstb-dev)")
if(NOT STB_INCLUDE_DIR)
  message(FATAL_ERROR "stb_image_write.h not found. Install stb: Debian/Ubuntu 'apt-get install libstb-dev', "
                      "vcpkg 'vcpkg install stb', or pass -DSTB_INCLUDE_DIR=<folder holding stb_image_write.h>.")
endif()

# ---- the engine ---------------------------------------------------------------
# core/ the course's engine and the contract; core/fast/ the speed-ups that
# change no pixel; core/robust/ the numerics reference/ relies on.
add_library(rt_core STATIC
  core/camera.cpp core/image.cpp core/parallel.cpp core/renderer.cpp core/sampler.cpp core/scene.cpp
  core/grid.cpp core/scene_registry.cpp core/shapes.cpp core/tracer.cpp
  core/fast/accel.cpp core/fast/bounds.cpp core/fast/bvh.cpp core/fast/direction_buffer.cpp
  core/fast/exposure_table.cpp core/fast/zlib_stream.cpp)
target_include_directories(rt_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(rt_core PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(rt_core PRIVATE PNG::PNG ZLIB::ZLIB)

# ---- the two implementations of the exercise contract -------------------------
# OBJECT libraries: their definitions go straight into each program, so the
# core's calls to Sphere::intersect & co. always find them.
set(RT_EXERCISE_FILES sphere.cpp plane.cpp box.cpp shading.cpp cylinder.cpp cone.cpp transformed.cpp glass.cpp grid.cpp)
list(TRANSFORM RT_EXERCISE_FILES REPLACE "\\.cpp$" "" OUTPUT_VARIABLE RT_EXERCISE_PARTS)  # sphere plane ...

# The student edition (tools/make-student-edition) has no reference/: then
# everything that needs the teacher's code is left out (render-reference,
# grader-reference, swap-in, the developers' tests, the benchmarks).
set(RT_HAVE_REFERENCE OFF)
if(EXISTS ${PROJECT_SOURCE_DIR}/reference/sphere.cpp)
  set(RT_HAVE_REFERENCE ON)
endif()

list(TRANSFORM RT_EXERCISE_FILES PREPEND ${PROJECT_SOURCE_DIR}/reference/ OUTPUT_VARIABLE RT_REFERENCE_SOURCES)
# (The lists RT_REFERENCE_SOURCES and RT_STUDENT_SOURCES also serve the grader's swap-in workers.)
if(RT_HAVE_REFERENCE)
add_library(rt_reference OBJECT ${RT_REFERENCE_SOURCES})
target_link_libraries(rt_reference PUBLIC rt_core)

# The tutorial's own formulas (reference/tutorial/), as a third definition of
# the contract: rt_naive with the tutorial's shadow test (the bench),
# rt_naive_student with the engine's, as a student who solved the exercises
# with the tutorial's formulas has it (tests/numerics, the grader's lesson).
# (Where the tutorial's way is the teacher's, as for transformed.cpp, glass.cpp and grid.cpp, reference/'s file serves.)
set(RT_NAIVE_SOURCES "")
foreach(file IN LISTS RT_EXERCISE_FILES)
  if(EXISTS ${PROJECT_SOURCE_DIR}/reference/tutorial/${file})
    list(APPEND RT_NAIVE_SOURCES ${PROJECT_SOURCE_DIR}/reference/tutorial/${file})
  else()
    list(APPEND RT_NAIVE_SOURCES ${PROJECT_SOURCE_DIR}/reference/${file})
  endif()
endforeach()
add_library(rt_naive OBJECT ${RT_NAIVE_SOURCES})
target_link_libraries(rt_naive PUBLIC rt_core)
target_compile_definitions(rt_naive PRIVATE RT_TUTORIAL_SHADOW_TEST)
add_library(rt_naive_student OBJECT ${RT_NAIVE_SOURCES})
target_link_libraries(rt_naive_student PUBLIC rt_core)
endif()

cmake_path(ABSOLUTE_PATH STUDENT_DIR BASE_DIRECTORY ${PROJECT_SOURCE_DIR} NORMALIZE OUTPUT_VARIABLE RT_STUDENT_PATH)
# The files of sheets 10 to 13 are optional in a student's folder: without
# them the course's own stubs stand in (their exercises are then not implemented).
set(RT_OPTIONAL_EXERCISE_FILES cylinder.cpp cone.cpp transformed.cpp glass.cpp grid.cpp)
set(RT_STUDENT_SOURCES "")
foreach(file IN LISTS RT_EXERCISE_FILES)
  if(EXISTS ${RT_STUDENT_PATH}/${file})
    list(APPEND RT_STUDENT_SOURCES ${RT_STUDENT_PATH}/${file})
  elseif(file IN_LIST RT_OPTIONAL_EXERCISE_FILES AND EXISTS ${PROJECT_SOURCE_DIR}/student/${file})
    message(STATUS "STUDENT_DIR=${STUDENT_DIR} has no ${file}: the course's stub student/${file} stands in")
    list(APPEND RT_STUDENT_SOURCES ${PROJECT_SOURCE_DIR}/student/${file})
  else()
    message(FATAL_ERROR "STUDENT_DIR=${STUDENT_DIR}: ${RT_STUDENT_PATH}/${file} does not exist. "
                        "The folder must hold ${RT_EXERCISE_FILES} (those of sheets 10 to 13, ${RT_OPTIONAL_EXERCISE_FILES}, may be left out).")
  endif()
endforeach()
# The student's files see only the contract: a copy of core/'s headers is
# their one include folder (not the project folder, where reference/ and
# the grader live), and tools/check_student_includes.cmake refuses a file
# that includes anything else of the project (e.g. "../reference/sphere.cpp").
file(GLOB_RECURSE RT_CONTRACT_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/core/*.h)
foreach(header IN LISTS RT_CONTRACT_HEADERS)
  configure_file(${PROJECT_SOURCE_DIR}/core/${header} ${CMAKE_BINARY_DIR}/contract/core/${header} COPYONLY)
endforeach()
add_library(rt_student OBJECT ${RT_STUDENT_SOURCES})
target_include_directories(rt_student SYSTEM PRIVATE ${CMAKE_BINARY_DIR}/contract)  # SYSTEM: warnings only for the student's own lines
# Warnings that catch this course's C++ traps in a student's file, as hints:
# -Wfloat-conversion a double passed to C's int abs() (or stored in an int),
# -Wabsolute-value (Clang) abs() of a double, -Wshadow a local variable that
# hides a member (a local `m` or `r` in Sphere's functions).
set(RT_STUDENT_WARNINGS
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wfloat-conversion -Wshadow>
  $<$<CXX_COMPILER_ID:Clang,AppleClang>:-Wabsolute-value>)
target_compile_options(rt_student PRIVATE ${RT_STUDENT_WARNINGS})
# The contract's headers precompiled once: a student's file then compiles in
# a fraction of the time (tools/grader-class rebuilds a class file by file).
set(RT_STUDENT_PRECOMPILED ${CMAKE_BINARY_DIR}/contract/core/shading.h ${CMAKE_BINARY_DIR}/contract/core/tracer.h)
target_precompile_headers(rt_student PRIVATE ${RT_STUDENT_PRECOMPILED})
if(NOT MSVC)
  # The stubs do not use their arguments yet; that is no mistake of the student.
  target_compile_options(rt_student PRIVATE -Wno-unused-parameter)
  set(stamps "")
  foreach(source IN LISTS RT_STUDENT_SOURCES)
    get_filename_component(name ${source} NAME_WE)
    set(stamp ${CMAKE_BINARY_DIR}/contract/checked-${name}.stamp)
    add_custom_command(OUTPUT ${stamp}
      COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DSOURCE=${source}
        -DCONTRACT=${CMAKE_BINARY_DIR}/contract "-DSYSTEM=${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}" -DSTAMP=${stamp}
        -P ${PROJECT_SOURCE_DIR}/tools/check_student_includes.cmake
      DEPENDS ${source} ${PROJECT_SOURCE_DIR}/tools/check_student_includes.cmake
      COMMENT "Checking what ${name}.cpp includes" VERBATIM)
    list(APPEND stamps ${stamp})
  endforeach()
  add_custom_target(rt_student_includes DEPENDS ${stamps})
  add_dependencies(rt_student rt_student_includes)
endif()
message(STATUS "Student code: ${RT_STUDENT_PATH}")

# ---- the scenes: every .cpp file in exercises/scenes/ -------------------------
# Two groups, so that a scene of your own rebuilds only what shows it:
# rt_graded_scenes are the scenes the grader renders (its reference pictures,
# and `random` for the checks that need many objects); the grader and its
# workers link only these. rt_scenes holds every other scene file, yours too;
# `render` and `render-reference` link both (RT_ALL_SCENES).
set(RT_GRADED_SCENE_NAMES example1 example2 example3 example4 example5 main random cylinder_cone affine glass grid)
set(RT_GRADED_SCENE_SOURCES "")
foreach(name IN LISTS RT_GRADED_SCENE_NAMES)
  list(APPEND RT_GRADED_SCENE_SOURCES ${PROJECT_SOURCE_DIR}/exercises/scenes/${name}.cpp)
endforeach()
add_library(rt_graded_scenes OBJECT ${RT_GRADED_SCENE_SOURCES})
target_link_libraries(rt_graded_scenes PUBLIC rt_core)
file(GLOB RT_SCENE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/exercises/scenes/*.cpp)
list(REMOVE_ITEM RT_SCENE_SOURCES ${RT_GRADED_SCENE_SOURCES})
set(RT_ALL_SCENES rt_graded_scenes)
if(RT_SCENE_SOURCES)
  add_library(rt_scenes OBJECT ${RT_SCENE_SOURCES})
  target_link_libraries(rt_scenes PUBLIC rt_core)
  list(APPEND RT_ALL_SCENES rt_scenes)
endif()

# ---- command-line helpers shared by the programs ------------------------------
add_library(rt_cli STATIC tools/cli/args.cpp tools/cli/open_file.cpp tools/render/render_args.cpp tools/cli/terminal.cpp)
target_link_libraries(rt_cli PUBLIC rt_core)

# ---- programs -----------------------------------------------------------------
# rt_add_render(NAME IMPLEMENTATION): the render program for one implementation.
function(rt_add_render name implementation)
  add_executable(${name} tools/render/render.cpp)
  target_link_libraries(${name} PRIVATE rt_${implementation} ${RT_ALL_SCENES} rt_cli rt_core)
  target_compile_definitions(${name} PRIVATE RT_IMPLEMENTATION="${implementation}" RT_PROGRAM_NAME="${name}")
endfunction()
rt_add_render(render student)
if(RT_HAVE_REFERENCE)
  rt_add_render(render-reference reference)
endif()
# The teacher's pictures of the scenes at the render size, for render --compare.
target_compile_definitions(render PRIVATE RT_TEACHER_PICTURES="${PROJECT_SOURCE_DIR}/exercises/pictures")


if(EXISTS ${PROJECT_SOURCE_DIR}/grader/CMakeLists.txt)
  add_subdirectory(grader)
endif()

# ---- tests --------------------------------------------------------------------
# The student's tests: one per exercise, passing once the exercise does (an
# IDE's test explorer shows them turning green one by one).
if(RT_EXERCISE_TESTS)
  enable_testing()
  foreach(exercise IN ITEMS "2 Sphere::intersect" "4 Sphere::get_normal" "5 diffuse_shader" "7 Plane::intersect"
                            "8 Box::get_normal" "9 reflected_direction" "10 reflection_shader"
                            "12 Cylinder::intersect" "13 Cylinder::get_normal" "15 Cone::intersect" "16 Cone::get_normal"
                            "18 Transformed::intersect" "19 Transformed::get_normal"
                            "22 refracted_direction" "23 reflectance" "24 refraction_shader"
                            "27 cell_of" "28 fill_grid" "29 grid_nearest")
    separate_arguments(parts UNIX_COMMAND "${exercise}")
    list(GET parts 0 number)
    list(GET parts 1 function)
    add_test(NAME "exercise ${number}: ${function}" COMMAND grader ${number} --output ${CMAKE_BINARY_DIR}/grader-output)
    set_tests_properties("exercise ${number}: ${function}" PROPERTIES LABELS exercises)
  endforeach()
endif()

if(RT_BUILD_TESTS)
  enable_testing()
  if(RT_HAVE_REFERENCE)
    add_subdirectory(tests)
  endif()
  # The tests a student edition has too (they need no teacher's code).
  add_subdirectory(tests/edition)
endif()

# The fuzz targets and the replay of their regression inputs (after the tests:
# their CTest tests need enable_testing()).
if(EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
# ---- benchmarks (bench/README.md; only smoke tests in CTest) --------------------
if(RT_BUILD_BENCH AND RT_HAVE_REFERENCE AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
