// Correct alternative for exercise 2: the quadratic with b/2
// (t = (-h ± sqrt(h² - ac)) / a with h = w·(v - m)).
#include <cmath>

#include "core/sphere.h"

namespace rt {

double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 mv = v - m;
    const double a = dot(w, w);
    const double h = dot(w, mv);
    const double c = dot(mv, mv) - r * r;
    const double quarter = h * h - a * c;
    if (quarter < 0.0) return inf;
    const double root = std::sqrt(quarter);
    for (double t : {(-h - root) / a, (-h + root) / a})
        if (t > 0.0 && dot(v + t * w - m, w) < 0.0) return t;
    return inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
