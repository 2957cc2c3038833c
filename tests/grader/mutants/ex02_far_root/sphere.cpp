// Mutant of exercise 2: takes the root with "+ sqrt", the far one where the
// ray leaves the sphere, and has no test whether the ray enters there.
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
    const double t = (-b + std::sqrt(discriminant)) / (2.0 * a);
    return t > 0.0 ? t : inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
