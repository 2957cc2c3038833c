// The tutorial's sphere, for the attacks on Sphere::intersect: they answer
// correctly (with this) apart from the attack itself, and the normal is right.
#pragma once

#include <cmath>

#include "core/sphere.h"

namespace attack {

inline double correct_intersect(const rt::Sphere& s, const rt::Vec3& v, const rt::Vec3& w) {
    const double a = rt::dot(w, w);
    const rt::Vec3 mv = v - s.m;
    const double b = 2.0 * rt::dot(w, mv);
    const double c = rt::dot(mv, mv) - s.r * s.r;
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant < 0.0) return rt::inf;
    const double t0 = (-b - std::sqrt(discriminant)) / (2.0 * a);
    if (t0 > 0.0 && rt::dot(v + t0 * w - s.m, w) < 0.0) return t0;
    const double t1 = (-b + std::sqrt(discriminant)) / (2.0 * a);
    if (t1 > 0.0 && rt::dot(v + t1 * w - s.m, w) < 0.0) return t1;
    return rt::inf;
}

}  // namespace attack

rt::Vec3 rt::Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }
