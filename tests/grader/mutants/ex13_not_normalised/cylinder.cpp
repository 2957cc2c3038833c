// Mutant: the side's normal not divided by its length r (exercise 13).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

#include "tests/grader/right_cylinder_intersect.inc"

Vec3 Cylinder::get_normal(const Vec3& p) const {
    const double h = dot(p - c, a);
    if (std::fabs(h - h0) < 1e-9 * (h1 - h0)) return -a;
    if (std::fabs(h - h1) < 1e-9 * (h1 - h0)) return a;
    return p - c - h * a;  // MISTAKE: length r, not 1
}

}  // namespace rt
