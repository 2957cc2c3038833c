// Mutant of exercise 7: forgets the test s > 0: a plane behind the ray is
// "hit" at a negative s.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double nw = dot(n, w);
    if (nw < 0.0) return -(d + dot(n, v)) / nw;
    return inf;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
