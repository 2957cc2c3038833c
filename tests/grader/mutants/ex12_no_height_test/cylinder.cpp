// Mutant: the side of the infinite cylinder, without the height test (exercise 12).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 d = v - c;
    const Vec3 dp = d - dot(d, a) * a, wp = w - dot(w, a) * a;
    double best = inf;
    const double A = dot(wp, wp), B = 2.0 * dot(dp, wp), C = dot(dp, dp) - r * r;
    const double disc = B * B - 4.0 * A * C;
    if (A > 0.0 && disc >= 0.0) {
        const double t = (-B - std::sqrt(disc)) / (2.0 * A);
        if (t > 0.0 && dot(w, dp + t * wp) < 0.0) best = t;  // MISTAKE: no h0 <= h <= h1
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
