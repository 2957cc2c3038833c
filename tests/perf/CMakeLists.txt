# Tests of the fast paths (label unit): the tree and every shortcut leave
# the image exactly as the plain tracer makes it; threads and anti-aliasing
# are deterministic; no allocation per pixel. A test binary of its own,
# because test_allocations.cpp replaces the global operator new.
add_executable(rt_perf_tests
  ../test_main.cpp test_accel.cpp test_grid.cpp test_skips.cpp test_threads_and_samples.cpp test_allocations.cpp)
target_link_libraries(rt_perf_tests PRIVATE rt_reference rt_graded_scenes rt_core doctest::doctest)
doctest_discover_tests(rt_perf_tests
  TEST_PREFIX "perf: "
  PROPERTIES LABELS unit
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The render program's new options.
rt_cli_test("random scene" 0 "wrote random.png \\(64 x 48\\)" CREATES random.png
            ARGS random --count 300 --seed 9 --width 64)
rt_cli_test("anti-aliasing" 0 "wrote aa.png \\(64 x 48\\)" CREATES aa.png ARGS main --spp 4 --width 64 -o aa.png)
rt_cli_test("no samples" 2 "--spp expects a whole number from 1" ARGS main --spp 0)
rt_cli_test("brute force is one thread" 2 "--brute-force renders with one thread" ARGS main --brute-force --threads 2)
rt_cli_test("too many objects" 2 "--count expects a whole number from 1 to" ARGS random --count 0)

# The brute-force path and the fast one write the same file.
add_test(NAME "cli: brute force and fast path write the same image"
  COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:render-reference>" -P ${CMAKE_CURRENT_SOURCE_DIR}/same_image.cmake
  WORKING_DIRECTORY ${RT_CLI_DIR})
set_tests_properties("cli: brute force and fast path write the same image" PROPERTIES LABELS cli)

# A system that refuses new threads: the work is done without them (Linux,
# where LD_PRELOAD can replace pthread_create; not with the sanitizers, whose
# runtime must be loaded first).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT RT_SANITIZE)
  add_library(rt_refuse_threads MODULE refuse_threads.cpp)
  add_test(NAME "cli: a system that refuses new threads gets the same image"
    COMMAND ${CMAKE_COMMAND} "-DPROGRAM=$<TARGET_FILE:render-reference>" "-DPRELOAD=$<TARGET_FILE:rt_refuse_threads>"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/refused_threads.cmake
    WORKING_DIRECTORY ${RT_CLI_DIR})
  set_tests_properties("cli: a system that refuses new threads gets the same image" PROPERTIES LABELS cli)
endif()
