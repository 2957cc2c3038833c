// Fault for grader --robustness: the tutorial's sphere with an input check
// of the student's own that throws for a direction that is not finite. The
// unit checks never pass such a ray, so exercise 2 passes; the stress case
// "NaN or infinity in the ray" does, and the lesson must report the
// exception like any crash (exit status 1) instead of dying with it.
#include <cmath>
#include <stdexcept>

#include "core/sphere.h"

namespace rt {

double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const double a = dot(w, w);
    if (!std::isfinite(a)) throw std::invalid_argument("Sphere::intersect: the direction w is not finite");
    const Vec3 mv = v - m;
    const double b = 2.0 * dot(w, mv);
    const double c = dot(mv, mv) - r * r;
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0) return inf;
    for (double t : {(-b - std::sqrt(discriminant)) / (2.0 * a), (-b + std::sqrt(discriminant)) / (2.0 * a)})
        if (t > 0.0 && dot(v + t * w - m, w) < 0.0) return t;
    return inf;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
