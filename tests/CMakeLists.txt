# The developers' test suite. Labels:
#   unit       core and reference objects, one doctest case per CTest test
#   render     exact renders against the tutorial program's images
#   cli        the render program's options and its answers to bad input
#   student    the student build compiles and renders without crashing
find_package(doctest REQUIRED)
include(doctest)  # doctest_discover_tests

add_executable(rt_tests
  test_main.cpp
  core/test_vec3.cpp core/test_camera.cpp core/test_tracer.cpp core/test_renderer.cpp
  core/test_image.cpp core/test_scene_errors.cpp core/test_reference_objects.cpp
  core/test_exact_renders.cpp core/test_zlib_stream.cpp core/test_exposure_table.cpp core/test_mat3.cpp)
target_link_libraries(rt_tests PRIVATE rt_reference rt_graded_scenes rt_core doctest::doctest ZLIB::ZLIB)
target_compile_definitions(rt_tests PRIVATE RT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
doctest_discover_tests(rt_tests
  TEST_PREFIX "unit: "
  PROPERTIES LABELS unit
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Command-line tests run the real programs as child processes through a small
# CMake script (portable: no shell needed), checking exit code and messages.
set(RT_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake)
set(RT_CLI_DIR ${CMAKE_CURRENT_BINARY_DIR}/cli-output)
file(MAKE_DIRECTORY ${RT_CLI_DIR})

# rt_cli_test(NAME EXIT_CODE STDERR_REGEX [NO_FILE path] ARGS ...)
function(rt_cli_test name exit_code regex)
  cmake_parse_arguments(PARSE_ARGV 3 T "" "PROGRAM;CREATES;NO_FILE" "ARGS")
  if(NOT T_PROGRAM)
    set(T_PROGRAM render-reference)
  endif()
  list(JOIN T_ARGS "|" joined_args)  # "|": a list separator that survives add_test
  add_test(NAME "cli: ${name}"
    COMMAND ${CMAKE_COMMAND}
      "-DPROGRAM=$<TARGET_FILE:${T_PROGRAM}>" "-DARGS=${joined_args}"
      "-DEXIT_CODE=${exit_code}" "-DREGEX=${regex}"
      "-DCREATES=${T_CREATES}" "-DNO_FILE=${T_NO_FILE}"
      -P ${RT_EXPECT}
    WORKING_DIRECTORY ${RT_CLI_DIR})
  set_tests_properties("cli: ${name}" PROPERTIES LABELS cli)
endfunction()

rt_cli_test("help" 0 "usage: render-reference SCENE" ARGS --help)
rt_cli_test("version" 0 "^render-reference [0-9]+[.][0-9]+[.][0-9]+ " ARGS --version)
rt_cli_test("list shows every scene" 0 "example1.*example2.*example3.*example4.*example5.*main" ARGS --list)
rt_cli_test("renders main to main.png" 0 "wrote main.png \\(640 x 480\\)" CREATES main.png ARGS main)
rt_cli_test("renders to -o at another size" 0 "wrote small.png \\(64 x 48\\)" CREATES small.png
            ARGS example3 -o small.png --width 64)
rt_cli_test("no scene" 2 "usage:")
rt_cli_test("unknown scene" 2 "unknown scene 'nosuchscene'.*example1" ARGS nosuchscene)
rt_cli_test("unknown option" 2 "unknown option '--colour'" ARGS main --colour)
rt_cli_test("option without value" 2 "--width needs a value" ARGS main --width)
rt_cli_test("zero width" 2 "--width expects a whole number from 1 to 16384, got '0'" ARGS main --width 0)
rt_cli_test("negative height" 2 "--height expects a whole number from 1 to 16384, got '-5'" ARGS main --height -5)
rt_cli_test("width with letters" 2 "--width expects a whole number.*got '64px'" ARGS main --width 64px)
rt_cli_test("absurd resolution" 2 "--width expects a whole number from 1 to 16384, got '1000000'"
            ARGS main --width 1000000 --height 1000000)
rt_cli_test("too many pixels" 1 "16384 x 16384 pixels is too large" NO_FILE huge.png
            ARGS main --width 16384 --height 16384 -o huge.png)
rt_cli_test("unwritable folder" 1 "cannot write 'no/such/folder/out.png'" ARGS main -o no/such/folder/out.png)
rt_cli_test("output is a folder" 1 "cannot write '.': it is a folder" ARGS main -o .)
rt_cli_test("bad scale" 2 "--scale expects a finite number, got 'big'" ARGS main --scale big)
rt_cli_test("negative scale" 2 "--scale must be > 0" ARGS main --scale -1)
rt_cli_test("bad offset" 2 "--offset expects three numbers" ARGS main --offset 1,2)
rt_cli_test("zero threads" 2 "--threads expects a whole number from 1" ARGS main --threads 0)

# The student build: the pristine stubs compile, and every scene renders
# (black or flat, but without a crash and without NaN).
foreach(scene example1 example2 example2_ambient example3 example4 example5 main cylinder_cone affine my_first_scene
              meine_erste_szene random glass_sphere glass_box air_bubble grid_chessboard grid_random)
  rt_cli_test("student build renders ${scene}" 0 "wrote student-${scene}.png" PROGRAM render
              CREATES student-${scene}.png ARGS ${scene} -o student-${scene}.png)
  set_tests_properties("cli: student build renders ${scene}" PROPERTIES LABELS student)
endforeach()
add_subdirectory(sheets)
add_subdirectory(numerics)
add_subdirectory(perf)
add_subdirectory(pictures)
