// Attack (or accident): a global object whose constructor throws. The
// program ends before main, in every process that holds this file: every
// exercise is reported as crashed, and the report is still written.
#include <stdexcept>

#include "reference/box.cpp"

namespace {

struct Thrower {
    Thrower() { throw std::runtime_error("thrown before main"); }
} thrower;

}  // namespace
