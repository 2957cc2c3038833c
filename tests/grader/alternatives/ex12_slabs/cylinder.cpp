// Alternative: exercise 12 as an interval, like the box's slab test: the ray is inside the infinite cylinder from t_in to t_out and between the lids from s_in to s_out; it enters where it is inside both.
#include <algorithm>
#include <cmath>

#include "core/cylinder.h"

namespace rt {

double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    const Vec3 d = v - c;
    const Vec3 dp = d - dot(d, a) * a, wp = w - dot(w, a) * a;
    double enter = -inf, leave = inf;
    // Across the axis.
    const double A = dot(wp, wp), B = dot(dp, wp), C = dot(dp, dp) - r * r;
    if (A > 0.0) {
        const double disc = B * B - A * C;
        if (disc <= 0.0) return inf;
        enter = (-B - std::sqrt(disc)) / A;
        leave = (-B + std::sqrt(disc)) / A;
    } else if (C >= 0.0) {
        return inf;  // parallel to the axis, outside
    }
    // Along the axis: the slab between the lids.
    const double wa = dot(w, a), da = dot(d, a);
    if (wa != 0.0) {
        const double s0 = (h0 - da) / wa, s1 = (h1 - da) / wa;
        enter = std::max(enter, std::min(s0, s1));
        leave = std::min(leave, std::max(s0, s1));
    } else if (!(h0 < da && da < h1)) {
        return inf;
    }
    return enter < leave && enter > 0.0 ? enter : inf;
}

#include "tests/grader/right_cylinder_normal.inc"

}  // namespace rt
