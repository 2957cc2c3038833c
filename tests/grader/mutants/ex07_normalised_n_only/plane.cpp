// Mutant of exercise 7: makes n a unit vector but leaves d as it is, which
// moves the plane when |n| != 1.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 unit = normalize(n);
    const double nw = dot(unit, w);
    if (nw < 0.0) {
        const double s = -(d + dot(unit, v)) / nw;
        if (s > 0.0) return s;
    }
    return inf;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
