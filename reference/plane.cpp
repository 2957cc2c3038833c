// Reference solution of exercise 7: the plane, exact at every scale.
#include <cmath>

#include "core/robust/exact_arithmetic.h"
#include "core/plane.h"

namespace rt {

namespace {

// d + a·b. The plain sum is exact enough unless its terms cancel, as for a
// ray that starts close to a plane far from the origin (d + n·v: two large
// numbers of opposite sign) or one that grazes it (n·w). Then it is
// recomputed as if in twice the precision (the rare, slower path).
inline double plane_sum(double d, const Vec3& a, const Vec3& b) {
    const double x = a.x * b.x, y = a.y * b.y, z = a.z * b.z;
    const double plain = d + ((x + y) + z);
    const double size = std::fabs(d) + std::fabs(x) + std::fabs(y) + std::fabs(z);
    if (std::fabs(plain) * 2.0 >= size) return plain;  // at most one bit lost: keep it
    return exact::offset_dot(d, a, b);
}

}  // namespace

// Exercise 7. Put the ray x = v + s*w into n·x + d = 0:
// n·v + s n·w + d = 0, so s = -(d + n·v) / (n·w).
double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double nw = plane_sum(0.0, n, w);
    // The ray comes from the side n points to only if it runs against n.
    // This also excludes rays parallel to the plane (n·w = +0 or -0, even
    // when the ray lies in the plane, where the formula would give 0/0) and
    // any NaN in the input (every comparison with NaN is false).
    if (!(nw < 0.0)) return inf;
    const double s = -plane_sum(d, n, v) / nw;
    // s <= 0: the plane lies behind the origin, or the origin is on it.
    // A hit too far away for a double (s = inf) is no hit either.
    return s > 0.0 ? s : inf;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
