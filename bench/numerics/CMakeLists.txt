# The bench of the numerical stress suite (issue "accurate at every scale");
# the suite itself is grader/robustness/stress (rt_stress), the tutorial's
# formulas reference/tutorial (rt_naive, rt_naive_student).
#
#   numerics-bench       1e6 trials per case, naive vs robust, float / double /
#                        long double, CSV into results/ (reference linked)
#   numerics-bench-naive the scene cases and scaled renders with rt_naive
#   numerics-bench-naive-student  the same with rt_naive_student

foreach(implementation reference naive naive_student)
  string(REPLACE "_" "-" suffix ${implementation})
  set(name numerics-bench-${suffix})
  if(implementation STREQUAL "reference")
    set(name numerics-bench)
  endif()
  add_executable(${name} numerics_bench.cpp)
  target_link_libraries(${name} PRIVATE rt_stress_compared rt_stress rt_${implementation} rt_graded_scenes rt_cli rt_core)
  target_compile_definitions(${name} PRIVATE RT_IMPLEMENTATION="${implementation}")
endforeach()

# The bench program itself, on a few trials (it must not rot between runs).
if(RT_BUILD_TESTS)
  add_test(NAME "numerics: bench runs (200 trials, no renders)"
           COMMAND numerics-bench --trials 200 --no-renders --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties("numerics: bench runs (200 trials, no renders)" PROPERTIES LABELS numerics)
endif()
