// Alternative: exercise 15 with the distance from the axis, |e⊥ + t w⊥| = tan(angle) h(t), squared.
#include <cmath>

#include "core/cone.h"

namespace rt {

double Cone::intersect(const Vec3& v, const Vec3& w) const {
    const double tan2 = std::tan(angle) * std::tan(angle);
    const Vec3 e = v - apex;
    const double ea = dot(e, a), wa = dot(w, a);
    const Vec3 ep = e - ea * a, wp = w - wa * a;
    double best = inf;
    const double A = dot(wp, wp) - tan2 * wa * wa;
    const double B = 2.0 * (dot(ep, wp) - tan2 * ea * wa);
    const double C = dot(ep, ep) - tan2 * ea * ea;
    const double disc = B * B - 4.0 * A * C;
    if (A != 0.0 && disc >= 0.0) {
        const double root = std::sqrt(disc);
        for (const double t : {(-B - root) / (2.0 * A), (-B + root) / (2.0 * A)}) {
            const double h = ea + t * wa;
            const Vec3 q = ep + t * wp;  // from the axis to the point
            // Entering: w runs against the side's normal, which is q/|q| tilted by -tan(angle) a.
            if (t > 0.0 && t < best && h >= 0.0 && h <= height && dot(w, q) - std::tan(angle) * norm(q) * wa < 0.0)
                best = t;
        }
    }
    if (wa < 0.0) {
        const double t = (height - ea) / wa;
        const Vec3 q = ep + t * wp;
        if (t > 0.0 && t < best && dot(q, q) <= base_radius() * base_radius()) best = t;
    }
    return best;
}

#include "tests/grader/right_cone_normal.inc"

}  // namespace rt
