// The test program's entry point: doctest's own main with its filters
// (run `rt_tests --help`).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
