// Fault: Box::get_normal writes through a wild pointer (like an array index
// far out of range) and crashes with SIGSEGV. The grader must report the
// crash for exercise 8 and grade the other exercises.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/box.h"

namespace rt {

#include "tests/grader/given_box_intersect.inc"

Vec3 Box::get_normal(const Vec3& p) const {
    volatile std::uintptr_t address = 8;  // volatile: the compiler cannot see it is no valid address
    *reinterpret_cast<volatile double*>(std::uintptr_t(address)) = p.x;
    return {0.0, 0.0, 0.0};
}

}  // namespace rt
