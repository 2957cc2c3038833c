// Mutant of exercise 2: the tutorial's formula, computed in float (7 digits).
#include <cmath>

#include "core/sphere.h"

namespace rt {

double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const float a = float(dot(w, w));
    const Vec3 mv = v - m;
    const float b = 2.0f * float(dot(w, mv));
    const float c = float(dot(mv, mv) - r * r);
    const float discriminant = b * b - 4.0f * a * c;
    if (discriminant < 0.0f) return inf;
    const float t0 = (-b - std::sqrt(discriminant)) / (2.0f * a);
    if (t0 > 0.0f && dot(v + double(t0) * w - m, w) < 0.0) return t0;
    const float t1 = (-b + std::sqrt(discriminant)) / (2.0f * a);
    if (t1 > 0.0f && dot(v + double(t1) * w - m, w) < 0.0) return t1;
    return inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
