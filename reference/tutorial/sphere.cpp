// The tutorial's sphere, exactly as its formulas read (b² - 4ac): the naive
// implementation the numerical stress bench compares the reference with.
// A third definition of the contract (rt_naive, rt_naive_student): for the
// numerical bench (bench/numerics), tests/numerics and the grader's self-test
// of its robustness lesson; never into render or a student's grader.
#include <cmath>

#include "core/sphere.h"

namespace rt {

// Exercise 2. A point x lies on the sphere if |x - m|² = r². Put in the ray
// x = v + t*w: |w|² t² + 2 w·(v - m) t + |v - m|² - r² = 0, a quadratic
// equation a t² + b t + c = 0 in t.
double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const double a = dot(w, w);
    const Vec3 mv = v - m;
    const double b = 2.0 * dot(w, mv);
    const double c = dot(mv, mv) - r * r;

    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0) return inf;  // the line passes the sphere by

    // Of the two roots t0 <= t1 take the first that lies ahead of the origin
    // (t > 0) and where the ray enters the sphere: there the ray direction w
    // points inwards, against the normal x - m.
    const double t0 = (-b - std::sqrt(discriminant)) / (2.0 * a);
    if (t0 > 0.0 && dot(v + t0 * w - m, w) < 0.0) return t0;
    const double t1 = (-b + std::sqrt(discriminant)) / (2.0 * a);
    if (t1 > 0.0 && dot(v + t1 * w - m, w) < 0.0) return t1;
    return inf;
}

// Exercise 4. The normal of a sphere points from the centre to the point.
Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
