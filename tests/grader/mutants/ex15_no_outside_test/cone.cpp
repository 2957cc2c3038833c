// Mutant: the first point ahead, whether the ray enters or leaves there (exercise 15).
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
            if (t > 0.0 && t < best && h >= 0.0 && h <= height) best = t;  // MISTAKE: no test that the ray enters
        }
    }
    if (wa != 0.0) {  // MISTAKE: the base also where the ray leaves through it (wa > 0)
        const double t = (height - ea) / wa;
        const Vec3 x = e + t * w;
        if (t > 0.0 && t < best && norm(x - dot(x, a) * a) <= base_radius()) best = t;
    }
    return best;
}

#include "tests/grader/right_cone_normal.inc"

}  // namespace rt
