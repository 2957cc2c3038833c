// doctest's implementation, compiled once into the grader. The grader has
// its own main(): the checks run in child processes through child.cpp.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>
