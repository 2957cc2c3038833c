// Mutant of exercise 7: s = (d + n·v) / (n·w), the minus sign lost.
#include <cmath>

#include "core/plane.h"

namespace rt {

double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double nw = dot(n, w);
    if (nw < 0.0) {
        const double s = (d + dot(n, v)) / nw;
        if (s > 0.0) return s;
    }
    return inf;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
