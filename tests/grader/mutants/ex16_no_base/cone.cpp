// Mutant: the side's normal everywhere, also on the base (exercise 16).
#include <cmath>

#include "core/cone.h"

namespace rt {

#include "tests/grader/right_cone_intersect.inc"

Vec3 Cone::get_normal(const Vec3& p) const {
    const double k = std::cos(angle) * std::cos(angle);
    const Vec3 x = p - apex;
    return normalize(k * x - dot(x, a) * a);  // MISTAKE: no base
}

}  // namespace rt
