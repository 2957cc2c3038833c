// Mutant of exercise 2: accepts the first root > 0 without the entering
// test: a reflected ray leaving the surface hits its own sphere at t ~ 1e-17.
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
    const double t0 = (-b - std::sqrt(discriminant)) / (2.0 * a);
    const double t1 = (-b + std::sqrt(discriminant)) / (2.0 * a);
    if (t0 > 0.0) return t0;
    if (t1 > 0.0) return t1;
    return inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
