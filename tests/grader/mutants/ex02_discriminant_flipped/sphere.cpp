// Mutant of exercise 2: the sign test of the discriminant the wrong way
// round: every line that meets the sphere is taken for a miss.
#include <cmath>

#include "core/sphere.h"

namespace rt {

double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const double a = dot(w, w);
    const Vec3 mv = v - m;
    const double b = 2.0 * dot(w, mv);
    const double c = dot(mv, mv) - r * r;
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant > 0.0) return inf;
    const double t0 = (-b - std::sqrt(discriminant)) / (2.0 * a);
    if (t0 > 0.0 && dot(v + t0 * w - m, w) < 0.0) return t0;
    return inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
