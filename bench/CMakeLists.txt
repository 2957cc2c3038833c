# The benchmarks (not part of CTest, except a smoke test that they start).
# See bench/README.md; bench/run.py runs everything and writes bench/results/.
find_package(benchmark QUIET)

# The numerical stress bench (numerics-bench, bench/numerics/README.md).
add_subdirectory(numerics)

# The time-against-error study: renders configurations in one process.
add_executable(rt-bench-tradeoff tradeoff.cpp)
target_link_libraries(rt-bench-tradeoff PRIVATE rt_reference rt_graded_scenes rt_cli rt_core)

if(benchmark_FOUND)
  add_executable(rt-bench-kernels kernels.cpp)
  target_link_libraries(rt-bench-kernels PRIVATE rt_reference rt_graded_scenes rt_core benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: rt-bench-kernels is not built (Debian: apt-get install libbenchmark-dev)")
endif()

# Writes a scene as a POV-Ray file (bench/povray/ holds the six tutorial scenes).
add_executable(rt-bench-pov export_pov.cpp)
target_link_libraries(rt-bench-pov PRIVATE rt_reference rt_graded_scenes rt_cli rt_core)

# The only bench test in CTest: the programs start and write their output.
if(RT_BUILD_TESTS)
  add_test(NAME "bench: tradeoff smoke test" COMMAND rt-bench-tradeoff --smoke -o ${CMAKE_CURRENT_BINARY_DIR}/smoke.csv)
  add_test(NAME "bench: pov export smoke test" COMMAND rt-bench-pov example5 -o ${CMAKE_CURRENT_BINARY_DIR}/smoke.pov)
  set_tests_properties("bench: tradeoff smoke test" "bench: pov export smoke test" PROPERTIES LABELS bench)
  if(benchmark_FOUND)
    add_test(NAME "bench: kernels smoke test" COMMAND rt-bench-kernels --benchmark_filter=BM_sphere --benchmark_min_time=0.001)
    set_tests_properties("bench: kernels smoke test" PROPERTIES LABELS bench)
  endif()
endif()
