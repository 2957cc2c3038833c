// Mutant of exercise 7: returns 0 for "no hit" instead of rt::inf.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double nw = dot(n, w);
    if (nw < 0.0) {
        const double s = -(d + dot(n, v)) / nw;
        if (s > 0.0) return s;
    }
    return 0.0;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
