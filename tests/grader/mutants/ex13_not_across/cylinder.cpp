// Mutant: the side's normal from c to p, the part along the axis not taken away (exercise 13).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

#include "tests/grader/right_cylinder_intersect.inc"

Vec3 Cylinder::get_normal(const Vec3& p) const {
    const double h = dot(p - c, a);
    if (std::fabs(h - h0) < 1e-9 * (h1 - h0)) return -a;
    if (std::fabs(h - h1) < 1e-9 * (h1 - h0)) return a;
    return normalize(p - c);  // MISTAKE: p - c - h a
}

}  // namespace rt
