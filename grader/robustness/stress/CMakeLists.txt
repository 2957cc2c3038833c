# rt_stress: the numerical stress cases of `grader --robustness` (the lesson
# of how robust the student's formulas are) and their exact oracle. It links no
# implementation of the exercise contract: whoever links it measures their
# own (the grader's worker the student's, bench/numerics the reference's).
add_library(rt_stress STATIC stress_kernels.cpp stress_scenes.cpp stress_report.cpp)
target_link_libraries(rt_stress PUBLIC rt_core)

# The tutorial's and the robust kernels to compare with (the numerics bench
# and the tests; a student edition has no such files).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/compared_kernels.cpp)
  add_library(rt_stress_compared STATIC compared_kernels.cpp)
  target_link_libraries(rt_stress_compared PUBLIC rt_stress rt_core)
endif()
