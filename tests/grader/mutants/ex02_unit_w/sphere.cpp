// Mutant of exercise 2: makes w a unit vector and returns the distance
// along the ray, not the t of v + t*w.
#include <cmath>

#include "core/sphere.h"

namespace rt {

double Sphere::intersect(const Vec3& v, const Vec3& w_given) const {
    const Vec3 w = normalize(w_given);
    const Vec3 mv = v - m;
    const double b = 2.0 * dot(w, mv);
    const double c = dot(mv, mv) - r * r;
    const double discriminant = b * b - 4.0 * c;
    if (discriminant < 0.0) return inf;
    const double t0 = (-b - std::sqrt(discriminant)) / 2.0;
    if (t0 > 0.0 && dot(v + t0 * w - m, w) < 0.0) return t0;
    const double t1 = (-b + std::sqrt(discriminant)) / 2.0;
    if (t1 > 0.0 && dot(v + t1 * w - m, w) < 0.0) return t1;
    return inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
