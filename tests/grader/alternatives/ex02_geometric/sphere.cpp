// Correct alternative for exercise 2: the geometric test (distance of the
// centre from the line) instead of the quadratic formula. A ray that starts
// inside or on the sphere never enters it.
#include <cmath>

#include "core/sphere.h"

namespace rt {

double Sphere::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 to_centre = m - v;
    const double outside = dot(to_centre, to_centre) - r * r;
    if (outside <= 0.0) return inf;                   // starts inside or on the surface
    const double length = norm(w);
    const double along = dot(to_centre, w) / length;  // distance to the foot of the perpendicular
    if (along < 0.0) return inf;                      // the sphere lies behind
    const double distance2 = dot(to_centre, to_centre) - along * along;
    if (distance2 > r * r) return inf;                // the line passes by
    const double half_chord = std::sqrt(r * r - distance2);
    return (along - half_chord) / length;
}

Vec3 Sphere::get_normal(const Vec3& p) const { return normalize(p - m); }

}  // namespace rt
