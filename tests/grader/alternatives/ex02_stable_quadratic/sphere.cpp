// Correct alternative for exercise 2: the quadratic solved without
// cancellation, q = -(b + sign(b) sqrt(D)) / 2, roots q/a and c/q.
#include <cmath>

#include "core/sphere.h"

namespace rt {

double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const double a = dot(w, w);
    const Vec3 mv = v - m;
    const double b = 2.0 * dot(w, mv);
    const double c = dot(mv, mv) - r * r;
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0) return inf;
    const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
    if (q == 0.0) return inf;
    const double t0 = std::min(q / a, c / q), t1 = std::max(q / a, c / q);
    if (t0 > 0.0 && dot(v + t0 * w - m, w) < 0.0) return t0;
    if (t1 > 0.0 && dot(v + t1 * w - m, w) < 0.0) return t1;
    return inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
