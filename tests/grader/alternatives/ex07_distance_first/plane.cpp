// Correct alternative for exercise 7: first the signed distance of v from
// the plane (it must be on the side n points to), then the direction.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double height = dot(n, v) + d;  // > 0: v lies on the side n points to
    if (height <= 0.0) return inf;
    const double approach = dot(n, w);
    if (approach >= 0.0) return inf;      // parallel, or running away
    return height / -approach;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
