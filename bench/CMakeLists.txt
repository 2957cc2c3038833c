# The benchmarks (not part of CTest, except a smoke test that they start).
# See bench/README.md; bench/run.py runs everything and writes bench/results/.
find_package(benchmark QUIET)

# The time-against-error study: renders configurations in one process.
add_executable(rt-bench-tradeoff tradeoff.cpp)
target_link_libraries(rt-bench-tradeoff PRIVATE rt_reference rt_scenes rt_core)

if(benchmark_FOUND)
  add_executable(rt-bench-kernels kernels.cpp)
  target_link_libraries(rt-bench-kernels PRIVATE rt_reference rt_scenes rt_core benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: rt-bench-kernels is not built (Debian: apt-get install libbenchmark-dev)")
endif()
