// Mutant: the side's normal straight away from the axis, as for a cylinder (exercise 16).
#include <cmath>

#include "core/cone.h"

namespace rt {

#include "tests/grader/right_cone_intersect.inc"

Vec3 Cone::get_normal(const Vec3& p) const {
    const Vec3 x = p - apex;
    const double h = dot(x, a);
    if (std::fabs(h - height) < 1e-9 * height) return a;
    return normalize(x - h * a);  // MISTAKE: not tilted
}

}  // namespace rt
