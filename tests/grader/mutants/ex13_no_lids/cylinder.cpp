// Mutant: the normal of the side everywhere, also on the lids (exercise 13).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

#include "tests/grader/right_cylinder_intersect.inc"

Vec3 Cylinder::get_normal(const Vec3& p) const {
    const double h = dot(p - c, a);
    return normalize(p - c - h * a);  // MISTAKE: no lids
}

}  // namespace rt
