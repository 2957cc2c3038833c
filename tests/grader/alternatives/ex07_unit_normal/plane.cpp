// Correct alternative for exercise 7: works with the unit normal and the
// distance d/|n| of the plane from the origin.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double length = norm(n);
    const Vec3 unit = n / length;
    const double distance = d / length;
    const double speed = dot(unit, w);
    if (!(speed < 0.0)) return inf;
    const double s = -(distance + dot(unit, v)) / speed;
    return s > 0.0 ? s : inf;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
