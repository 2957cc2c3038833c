# rt_stress: the numerical stress cases of `grader --robustness` (the lesson
# of how robust the student's formulas are), their exact oracle, and the
# tutorial's and the robust kernels to compare with. It links no
# implementation of the exercise contract: whoever links it measures their
# own (the grader's worker the student's, bench/numerics both).
add_library(rt_stress STATIC stress_kernels.cpp stress_scenes.cpp stress_report.cpp)
target_link_libraries(rt_stress PUBLIC rt_core)
