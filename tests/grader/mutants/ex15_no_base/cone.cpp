// Mutant: the base forgotten (exercise 15).
#include <cmath>

#include "core/cone.h"

namespace rt {

double Cone::intersect(const Vec3& v, const Vec3& w) const {
    const double k = std::cos(angle) * std::cos(angle);
    const Vec3 e = v - apex;
    const double ea = dot(e, a), wa = dot(w, a);
    double best = inf;
    const double A = wa * wa - k * dot(w, w);
    const double B = 2.0 * (ea * wa - k * dot(e, w));
    const double C = ea * ea - k * dot(e, e);
    const double disc = B * B - 4.0 * A * C;
    if (A != 0.0 && disc >= 0.0) {
        for (const double sign : {-1.0, 1.0}) {
            const double t = (-B + sign * std::sqrt(disc)) / (2.0 * A);
            const Vec3 x = e + t * w;
            const double h = dot(x, a);
            const Vec3 outward = std::cos(angle) * std::cos(angle) * x - h * a;
            if (t > 0.0 && t < best && h >= 0.0 && h <= height && dot(w, outward) < 0.0) best = t;
        }
    }
    // MISTAKE: no base
    return best;
}

#include "tests/grader/right_cone_normal.inc"

}  // namespace rt
