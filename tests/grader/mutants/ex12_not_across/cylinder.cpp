// Mutant: d and w put into the quadratic as they are, not their parts across the axis (exercise 12).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 d = v - c;
    const Vec3 dp = d - dot(d, a) * a, wp = w - dot(w, a) * a;
    double best = inf;
    const double A = dot(w, w), B = 2.0 * dot(d, w), C = dot(d, d) - r * r;  // MISTAKE: d, w instead of dp, wp
    const double disc = B * B - 4.0 * A * C;
    if (A > 0.0 && disc >= 0.0) {
        const double t = (-B - std::sqrt(disc)) / (2.0 * A);
        const double h = dot(d + t * w, a);
        if (t > 0.0 && h >= h0 && h <= h1 && dot(w, dp + t * wp) <= 0.0) best = t;
    }
    const double wa = dot(w, a);
    if (wa != 0.0) {
        const double lid = wa > 0.0 ? h0 : h1;
        const double t = (lid - dot(d, a)) / wa;
        const Vec3 q = dp + t * wp;
        if (t > 0.0 && t < best && dot(q, q) <= r * r) best = t;
    }
    return best;
}

#include "tests/grader/right_cylinder_normal.inc"

}  // namespace rt
