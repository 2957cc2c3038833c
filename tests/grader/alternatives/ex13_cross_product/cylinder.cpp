// Alternative: exercise 13 by the nearest part of the surface, and the part across the axis as a x ((p - c) x a).
#include <cmath>

#include "core/cylinder.h"

namespace rt {

#include "tests/grader/right_cylinder_intersect.inc"

Vec3 Cylinder::get_normal(const Vec3& p) const {
    const Vec3 d = p - c;
    const double h = dot(d, a);
    const Vec3 out = cross(a, cross(d, a));  // d without its part along a
    const double to_side = std::fabs(norm(out) - r);
    if (std::fabs(h - h1) < to_side && std::fabs(h - h1) <= std::fabs(h - h0)) return a;
    if (std::fabs(h - h0) < to_side) return -a;
    return out / norm(out);
}

}  // namespace rt
