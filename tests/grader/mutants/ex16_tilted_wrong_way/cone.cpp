// Mutant: the side's normal tilted towards the base instead of back towards the tip (exercise 16).
#include <cmath>

#include "core/cone.h"

namespace rt {

#include "tests/grader/right_cone_intersect.inc"

Vec3 Cone::get_normal(const Vec3& p) const {
    const Vec3 x = p - apex;
    const double h = dot(x, a);
    if (std::fabs(h - height) < 1e-9 * height) return a;
    const Vec3 u = normalize(x - h * a);
    return std::cos(angle) * u + std::sin(angle) * a;  // MISTAKE: + sin
}

}  // namespace rt
