# The numerical stress suite and its bench (issue "accurate at every scale").
#
#   rt_stress            library: the stress cases, the oracle, the naive and
#                        robust kernels (for tests/numerics, the bench and
#                        `grader --robustness`; links no implementation)
#   rt_naive             the tutorial's formulas as an implementation of the
#                        exercise contract (OBJECT library, bench only)
#   numerics-bench       1e6 trials per case, naive vs robust, float / double /
#                        long double, CSV into results/ (reference linked)
#   numerics-bench-naive the scene cases and scaled renders with rt_naive
#   numerics-bench-naive-student  the same with rt_naive_student
add_library(rt_stress STATIC stress_kernels.cpp stress_scenes.cpp stress_report.cpp)
target_link_libraries(rt_stress PUBLIC rt_core)

list(TRANSFORM RT_EXERCISE_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/naive/ OUTPUT_VARIABLE RT_NAIVE_SOURCES)
add_library(rt_naive OBJECT ${RT_NAIVE_SOURCES})
target_link_libraries(rt_naive PUBLIC rt_core)
target_compile_definitions(rt_naive PRIVATE RT_TUTORIAL_SHADOW_TEST)
# The same formulas with the engine's shadow test: a student who solved the
# exercises with the tutorial's formulas (tests/numerics checks that this
# still reproduces the tutorial's images exactly).
add_library(rt_naive_student OBJECT ${RT_NAIVE_SOURCES})
target_link_libraries(rt_naive_student PUBLIC rt_core)

foreach(implementation reference naive naive_student)
  string(REPLACE "_" "-" suffix ${implementation})
  set(name numerics-bench-${suffix})
  if(implementation STREQUAL "reference")
    set(name numerics-bench)
  endif()
  add_executable(${name} numerics_bench.cpp)
  target_link_libraries(${name} PRIVATE rt_stress rt_${implementation} rt_scenes rt_cli rt_core)
  target_compile_definitions(${name} PRIVATE RT_IMPLEMENTATION="${implementation}")
endforeach()
