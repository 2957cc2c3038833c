// Mutant: every normal turned round (exercise 13).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

#include "tests/grader/right_cylinder_intersect.inc"

Vec3 Cylinder::get_normal(const Vec3& p) const {
    const double h = dot(p - c, a);
    if (std::fabs(h - h0) < 1e-9 * (h1 - h0)) return a;   // MISTAKE: -(-a)
    if (std::fabs(h - h1) < 1e-9 * (h1 - h0)) return -a;  // MISTAKE
    return normalize(c + h * a - p);                      // MISTAKE: towards the axis
}

}  // namespace rt
