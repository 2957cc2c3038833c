# The numerical stress tests (label numerics): the stress suite of
# grader/robustness/stress (rt_stress) on few trials, so that it runs in seconds, and
# the scale-invariance renders of the six scenes at 160 x 120.
add_executable(rt_numerics_tests
  ${PROJECT_SOURCE_DIR}/tests/test_main.cpp
  test_scale_invariance.cpp test_stress.cpp test_kernels.cpp test_cylinder_cone.cpp test_glass.cpp)
target_link_libraries(rt_numerics_tests PRIVATE rt_stress_compared rt_stress rt_reference rt_graded_scenes rt_core doctest::doctest)
doctest_discover_tests(rt_numerics_tests
  TEST_PREFIX "numerics: "
  PROPERTIES LABELS numerics
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

add_executable(rt_naive_student_tests ${PROJECT_SOURCE_DIR}/tests/test_main.cpp test_naive_student.cpp)
target_link_libraries(rt_naive_student_tests PRIVATE rt_naive_student rt_graded_scenes rt_core doctest::doctest)
target_compile_definitions(rt_naive_student_tests PRIVATE RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
doctest_discover_tests(rt_naive_student_tests
  TEST_PREFIX "numerics: "
  PROPERTIES LABELS numerics
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

