# Fuzzing (issue "accurate at every scale", part 6).
#
# With any compiler: fuzz-replay-png and fuzz-replay-render-args run the
# targets on the inputs kept in corpus/ (CTest label fuzz): every input the
# fuzzer ever found stays a regression test.
# With Clang and -DRT_FUZZ=ON: fuzz-png and fuzz-render-args, libFuzzer
# programs with AddressSanitizer and UBSan; tools/fuzz.sh runs them for a
# bounded time and merges what they find into corpus/.
foreach(target png render_args)
  string(REPLACE "_" "-" name ${target})
  add_executable(fuzz-replay-${name} fuzz_${target}.cpp replay_main.cpp)
  target_link_libraries(fuzz-replay-${name} PRIVATE rt_cli rt_core)
  if(RT_BUILD_TESTS)
    add_test(NAME "fuzz: ${name} corpus replays without a crash"
             COMMAND fuzz-replay-${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties("fuzz: ${name} corpus replays without a crash" PROPERTIES LABELS fuzz)
  endif()
  if(RT_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "RT_FUZZ needs Clang (libFuzzer): configure with CXX=clang++")
    endif()
    add_executable(fuzz-${name} fuzz_${target}.cpp)
    target_compile_options(fuzz-${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz-${name} PRIVATE rt_cli rt_core)
  endif()
endforeach()
