// Mutant: the first point ahead, whether the ray enters or leaves there (exercise 12).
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
        for (const double sign : {-1.0, 1.0}) {  // MISTAKE: both roots, no test that the ray enters
            const double t = (-B + sign * std::sqrt(disc)) / (2.0 * A);
            const double h = dot(d + t * w, a);
            if (t > 0.0 && t < best && h >= h0 && h <= h1) best = t;
        }
    }
    const double wa = dot(w, a);
    if (wa != 0.0) {
        for (const double lid : {h0, h1}) {  // MISTAKE: both lids, entering or not
            const double t = (lid - dot(d, a)) / wa;
            const Vec3 q = dp + t * wp;
            if (t > 0.0 && t < best && dot(q, q) <= r * r) best = t;
        }
    }
    return best;
}

#include "tests/grader/right_cylinder_normal.inc"

}  // namespace rt
