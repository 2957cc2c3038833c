// Mutant: every normal turned round (exercise 16).
#include <cmath>

#include "core/cone.h"

namespace rt {

#include "tests/grader/right_cone_intersect.inc"

Vec3 Cone::get_normal(const Vec3& p) const {
    const double k = std::cos(angle) * std::cos(angle);
    const Vec3 x = p - apex;
    const double h = dot(x, a);
    if (std::fabs(h - height) < 1e-9 * height) return -a;  // MISTAKE
    return normalize(h * a - k * x);                       // MISTAKE
}

}  // namespace rt
