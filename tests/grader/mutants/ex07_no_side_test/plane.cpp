// Mutant of exercise 7: only avoids dividing by 0; the plane is then hit
// from both sides.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double nw = dot(n, w);
    if (nw == 0.0) return inf;
    const double s = -(d + dot(n, v)) / nw;
    return s > 0.0 ? s : inf;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
