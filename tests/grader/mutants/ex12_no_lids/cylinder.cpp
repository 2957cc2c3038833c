// Mutant: the side only, the lids forgotten (exercise 12).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 d = v - c;
    const Vec3 dp = d - dot(d, a) * a, wp = w - dot(w, a) * a;
    const double A = dot(wp, wp), B = 2.0 * dot(dp, wp), C = dot(dp, dp) - r * r;
    const double disc = B * B - 4.0 * A * C;
    if (A > 0.0 && disc >= 0.0) {
        const double t = (-B - std::sqrt(disc)) / (2.0 * A);
        const double h = dot(d + t * w, a);
        if (t > 0.0 && h >= h0 && h <= h1 && dot(w, dp + t * wp) < 0.0) return t;
    }
    return inf;  // MISTAKE: no lids
}

#include "tests/grader/right_cylinder_normal.inc"

}  // namespace rt
