#!/bin/sh
# Builds the whole project with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-sanitize/, option RT_SANITIZE) and runs the full test suite there.
# Any memory error, leak or undefined behaviour stops its test, which fails.
#
#   tools/sanitize.sh              (GCC or Clang: CXX=clang++ tools/sanitize.sh)
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRT_SANITIZE=ON >/dev/null
cmake --build build-sanitize --parallel 2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-sanitize --output-on-failure --parallel 2
