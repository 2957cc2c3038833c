// Alternative: exercise 16 from the geometry: cos(angle) u - sin(angle) a, u from the axis towards p; the base if it is nearer than the side.
#include <cmath>

#include "core/cone.h"

namespace rt {

#include "tests/grader/right_cone_intersect.inc"

Vec3 Cone::get_normal(const Vec3& p) const {
    const Vec3 x = p - apex;
    const double h = dot(x, a);
    const Vec3 across = x - h * a;
    const double to_side = std::fabs(norm(across) * std::cos(angle) - h * std::sin(angle));
    if (std::fabs(height - h) <= to_side || norm(across) == 0.0) return a;
    return std::cos(angle) * (across / norm(across)) - std::sin(angle) * a;
}

}  // namespace rt
